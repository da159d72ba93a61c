# quadflow pattern, format 1 (patterns/README.md)
pattern  disk0
source   seed Figure 2, the pattern without corners: a square in a ring of four quads (O-grid)
points   8
 -0.45 -0.45    # 0 square, valence 3
  0.45 -0.45    # 1 square, valence 3
  0.45  0.45    # 2 square, valence 3
 -0.45  0.45    # 3 square, valence 3
 -0.707 -0.707  # 4 boundary
  0.707 -0.707  # 5 boundary
  0.707  0.707  # 6 boundary
 -0.707  0.707  # 7 boundary
boundary 4 5 6 7
corners  none
quads    5
  0 1 2 3
  4 5 1 0
  5 6 2 1
  6 7 3 2
  7 4 0 3
chords   3
w  2 2 0        # the whole loop: N = 2 s_1 + 2 s_2; s_3 (the ring) crosses no side
mirror   no
