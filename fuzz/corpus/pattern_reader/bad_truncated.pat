# a bad pattern: the file ends inside the quads
pattern  truncated
points   4
  0 0
  1 0
  1 1
  0 1
boundary 0 1 2 3
corners  0 1 2 3
quads    2
  0 1 2 3
