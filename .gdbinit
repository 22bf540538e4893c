# gdb reads this file when started in the repository's root folder, once ~/.gdbinit allows it:
#   add-auto-load-safe-path /path/to/the/repository/.gdbinit
source scripts/gdb/rl_printers.py
