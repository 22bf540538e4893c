# Run by print_eigen.cmake after the printers are loaded; print_eigen.expected holds the output.
set pagination off
set print address off
break stop_here
run
print q
print v
print fixed
print counts
print point
print pairs
print tall
print empty
rl-row q 2
rl-row tall 29
rl-row pairs 1
up
print q
print/r v.m_storage.m_rows
