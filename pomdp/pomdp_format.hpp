// Tony Cassandra's .POMDP text format (the format of pomdp-solve and of the problems collected on
// pomdp.org), read into a FinitePomdp and written back. docs/pomdp-format.md is the full page.
//
//   # The tiger problem (Kaelbling, Littman & Cassandra 1998)
//   discount: 0.95
//   values: reward
//   states: tiger-left tiger-right
//   actions: listen open-left open-right
//   observations: hear-left hear-right
//   start: uniform
//
//   T: listen identity
//   T: open-left uniform
//   T: open-right uniform
//
//   O: listen
//   0.85 0.15
//   0.15 0.85
//   O: open-left uniform
//   O: open-right uniform
//
//   R: listen : * : * : * -1
//   R: open-left : tiger-left : * : * -100
//   ...
//
// The text is a sequence of words; spaces, tabs and line breaks only separate them, and ':' and
// '*' are words of their own ("T:listen:*" is "T : listen : *"). A comment starts with '#' and
// runs to the end of the line.
//
// The preamble, in any order, before everything else:
//   discount: G                 γ, in [0, 1]                                         (required)
//   values: reward | cost       cost: every R value below is negated            (default reward)
//   states: N | NAME ...        N states named "0" .. "N-1", or one name each        (required)
//   actions: N | NAME ...                                                            (required)
//   observations: N | NAME ...                                                       (required)
// A NAME is a letter followed by letters, digits, '_' and '-', and not one of the format's words
// (discount values states actions observations start include exclude reward cost uniform
// identity reset T O R). Wherever a state, action or observation is expected, its name or its
// 0-based index may be written, and in T:, O: and R: entries also `*`, which means every one.
//
// Then, optionally, the initial belief b₀ (uniform if it is not given):
//   start: P0 P1 ... P(S-1)     one probability per state
//   start: NAME | start: INDEX  that state with probability 1 (INDEX: one whole number, S ≥ 2)
//   start: uniform
//   start include: STATE ...    uniform over the states listed
//   start exclude: STATE ...    uniform over the states not listed
//
// Then the entries, in any order and number. A later entry overwrites what an earlier one set for
// the same numbers (as in Cassandra's parser); whatever no entry sets is 0.
//   T: a : s : s′ P             T(s′|s,a) = P
//   T: a : s   ROW              T(·|s,a): S probabilities, or `uniform`, or `reset` (= b₀)
//   T: a       MATRIX           T(·|·,a): S×S probabilities (row s, column s′), or `identity`,
//                               or `uniform`
//   O: a : s′ : o P             Z(o|s′,a) = P
//   O: a : s′  ROW              Z(·|s′,a): O probabilities, or `uniform`
//   O: a       MATRIX           Z(·|·,a): S×O probabilities (row s′, column o), or `uniform`
//   R: a : s : s′ : o V         R(a,s,s′,o) = V
//   R: a : s : s′  ROW          R(a,s,s′,·): O numbers
//   R: a : s   MATRIX           R(a,s,·,·): S×O numbers (row s′, column o)
// Numbers are written 1, 0.85, -1, 1e-3, 2.5E+2 (a probability has no sign and is in [0, 1]).
//
// The reward. The toolkit's model has R(s,a), the expected reward of doing a in s; the file's
// R(a,s,s′,o) is reduced to it after every T and O entry has been read:
//
//   R(s,a) = Σ_s′ T(s′|s,a) Σ_o Z(o|s′,a) R(a,s,s′,o)
//
// (exactly the number V when R(a,s,s′,o) = V for every o and every s′ with T(s′|s,a) > 0, as in
// `R: a : s : * : * V`: no rounding from the sums).
// This is the reward every solver of the toolkit maximises in expectation; a file whose rewards
// depend on s′ or o is read faithfully, but written back as R(s,a).
//
// Errors. parse_pomdp throws rl::ParseError "file:line:column: what is wrong; what is allowed"
// for every malformed text: an unknown keyword, a name that is not declared, an index out of
// range, a row or matrix with the wrong number of entries, a missing preamble item, a bad number,
// a probability outside [0, 1], an entry in the wrong place. A text that parses but is not a valid
// model (a row of T or Z that does not sum to 1 within 1e-9, a start that does not) makes
// PomdpBuilder::build() throw rl::InvalidModel, whose message starts with the file name:
//   "pomdps/mine.pomdp: T(·|s=tiger-left, a=listen) sums to 0.9, not 1".
// Nothing else is thrown (std::bad_alloc aside): a file may declare at most kMaxPomdpEntries
// matrix entries, S·S·A + S·O·A.
#pragma once

#include <string>
#include <string_view>

#include "pomdp/finite_pomdp.hpp"

namespace rl::pomdp {

inline constexpr long kMaxPomdpEntries = 10'000'000;

// Parses a .POMDP text. `name` is the file name used in error messages; the model is named after
// it without its folder and its ".pomdp" extension ("pomdps/tiger.pomdp" -> "tiger"). States,
// actions and observations declared by a count N are named "0" .. "N-1". Throws rl::ParseError
// or rl::InvalidModel, as above.
FinitePomdp parse_pomdp(std::string_view text, const std::string& name);

// Reads and parses a file. A file that cannot be opened or read is a ParseError at line 0,
// column 0 whose message is "PATH: cannot open the .POMDP file (reason)".
FinitePomdp load_pomdp(const std::string& path);

// The model as a .POMDP text that parse_pomdp reads back to the same numbers (every double is
// written in its shortest exact form): the preamble, `start:` with b₀, each T(·|·,a) and Z(·|·,a)
// as a matrix, and R(s,a) as `R: a : s : * : * V` (only the pairs where it is not 0). The names
// are written as they are when each is a NAME as above and they are distinct; names "0" .. "N-1"
// are written as the count N. Throws rl::InvalidModel naming the first name that cannot be
// written (a space, a leading digit, a word of the format, a duplicate).
std::string write_pomdp(const FinitePomdp& pomdp);

}  // namespace rl::pomdp
