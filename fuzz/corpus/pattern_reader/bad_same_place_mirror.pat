# qmat 1 (patterns/README.md)
pattern  lens2
source   seed Figure 2, the twonce 3
points   8
 -1.5  0.0    # 0 corner
 -0.5  0.0    # 1 on side 1
  0.5    1.2    # 5 on side 2
 -0.5  0.6    # 6 valence 3
  0.5  0.6    # 7 va 2
 -1.0  1.2    # 5 on side 2
 -0.5  0.6    # 6 valence 3
  0.5  0.6    # 7 valence 3
boundary 0 1 2 3 4 5
corners  0 3
quads    4
  1 2 7 6
  0 1 6 5
  6 7 4 5
  2 3 4 7
chords   3
w  2 1 0      # side 1 (0-3): N_1 = 2 s_1 + s_2
w  0 1 2      # side 2 (3-0): mirror   no
