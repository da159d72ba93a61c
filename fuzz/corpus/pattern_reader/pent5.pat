# quadflow pattern, format 1 (patterns/README.md)
pattern  pent5
source   seed Figure 2, the five-corner pattern: five quads around a vertex of valence 5
points   11
  0.0     0.0      # 0 centre, valence 5
  0.0    -1.0      # 1 corner
  0.769  -0.559    # 2 middle of side 1
  0.951  -0.309    # 3 corner
  0.769   0.559    # 4 middle of side 2
  0.588   0.809    # 5 corner
  0.0     0.809    # 6 middle of side 3
 -0.588   0.809    # 7 corner
 -0.769   0.559    # 8 middle of side 4
 -0.951  -0.309    # 9 corner
 -0.769  -0.559    # 10 middle of side 5
boundary 1 2 3 4 5 6 7 8 9 10
corners  1 3 5 7 9
quads    5
  1 2 0 10
  3 4 0 2
  5 6 0 4
  7 8 0 6
  9 10 0 8
chords   5
w  1 1 0 0 0
w  0 0 1 1 0
w  0 1 0 0 1
w  1 0 0 1 0
w  0 0 1 0 1
mirror   no
