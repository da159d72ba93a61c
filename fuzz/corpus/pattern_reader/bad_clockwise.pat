# a bad pattern: its quad runs clockwise
pattern  clockwise
points   4
  0 0
  1 0
  1 1
  0 1
boundary 0 1 2 3
corners  0 1 2 3
quads    1
  0 3 2 1
chords   2
w  1 0
w  0 1
w  1 0
w  0 1
