# quadflow pattern, format 1 (patterns/README.md)
pattern  tri3
source   seed Figure 2, the three-corner pattern: three quads around a vertex of valence 3
points   7
  0.0   0.0     # 0 centre, valence 3
  0.0  -1.0     # 1 corner
  0.866 -0.5    # 2 middle of side 1
  0.866  1.0    # 3 corner ... drawn as a triangle with its corners at 1, 3, 5
  0.0    1.0    # 4 middle of side 2
 -0.866  1.0    # 5 corner
 -0.866 -0.5    # 6 middle of side 3
boundary 1 2 3 4 5 6
corners  1 3 5
quads    3
  1 2 0 6
  3 4 0 2
  5 6 0 4
chords   3
w  1 1 0       # side 1: N_1 = s_1 + s_2
w  1 0 1       # side 2: N_2 = s_1 + s_3
w  0 1 1       # side 3: N_3 = s_2 + s_3
mirror   no
