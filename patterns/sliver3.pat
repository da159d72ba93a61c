# quadflow pattern, format 1 (patterns/README.md)
pattern  sliver3
source   quadflow: a three-corner sliver whose first side is one segment: a strip from side 1, two strips to the tip
points   10
  0.0   1.0     # 0 corner A (side 1: A to B, the short side)
  0.0  -1.0     # 1 corner B
  3.0  -0.7     # 2 on side 2, in three quads: where the strip splits into two
  8.0  -0.2     # 3 on side 2
  10.0  0.0     # 4 corner T, the tip
  8.5   0.15    # 5 on side 3
  4.0   0.6     # 6 on side 3
  3.0   0.7     # 7 on side 3
  4.2   0.0     # 8 valence 3, the split
  8.2   0.0     # 9 valence 3, in front of the tip
boundary 0 1 2 3 4 5 6 7
corners  0 1 4
quads    5
  0 1 2 7       # the strip from side 1
  7 2 8 6       # the split: one more segment on side 3 than on side 2
  8 2 3 9       # the strip along side 2
  6 8 9 5       # the strip along side 3
  5 9 3 4       # the tip
chords   4
w  1 0 0 0      # side 1 (A to B): N_1 = s_1
w  1 1 1 0      # side 2 (B to T): N_2 = s_1 + s_2 + s_3
w  0 1 1 2      # side 3 (T to A): N_3 = s_2 + s_3 + 2 s_4
mirror   yes
