# a bad pattern: a quad names a vertex that does not exist
pattern  out_of_range
points   4
  0 0
  1 0
  1 1
  0 1
boundary 0 1 2 3
corners  0 1 2 3
quads    1
  0 1 2 7
chords   2
w  1 0
w  0 1
w  1 0
w  0 1
