# a bad pattern: an interior point drawn on a boundary point (a fuzzer's find: the quads
# around it read as counter-clockwise, their mirror image as flat)
pattern  same_place
points   5
  0 0
  2 0
  2 2
  0 2
  2 0
boundary 0 1 2 3
corners  0 1 2 3
quads    1
  0 1 2 3
chords   2
w  1 0
w  0 1
w  1 0
w  0 1
