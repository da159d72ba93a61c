# a bad pattern: side 2's w row does not match the layout
pattern  wrong_w
points   4
  0 0
  1 0
  1 1
  0 1
boundary 0 1 2 3
corners  0 1 2 3
quads    1
  0 1 2 3
chords   2
w  1 0
w  1 0
w  1 0
w  0 1
