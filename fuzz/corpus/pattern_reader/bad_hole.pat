# a bad pattern: a ring of four quads around a hole (not a disk)
pattern  hole
points   8
  0 0
  3 0
  3 3
  0 3
  1 1
  2 1
  2 2
  1 2
boundary 0 1 2 3
corners  0 1 2 3
quads    4
  0 1 5 4
  1 2 6 5
  2 3 7 6
  3 0 4 7
chords   2
w  1 0
w  0 1
w  1 0
w  0 1
