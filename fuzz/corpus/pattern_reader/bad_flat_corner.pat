# a bad pattern: a vertex between corners lies in a single quad (a hidden corner)
pattern  flat_corner
points   6
  0 0
  1 0
  2 0
  2 1
  1 1
  0 1
boundary 0 1 2 3 4 5
corners  0 2 5
quads    2
  0 1 4 5
  1 2 3 4
chords   3
w  1 1 0
w  0 1 1 0
w  1 0
