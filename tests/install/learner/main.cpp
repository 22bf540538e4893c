// lesson-control with the learners registered in this project added.
#include "lessons/cli/registry.hpp"

int main(int argc, char** argv) {
  return rl::cli::run_lesson("lesson-control", argc, argv);
}
