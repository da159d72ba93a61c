# quadflow pattern, format 1 (patterns/README.md)
pattern  quad4-l
source   quadflow, issue 04: pent5 and tri3 glued along a side, a vertex of valence 5 and one of valence 3; sides 2 and 3 longer than sides 4 and 1 by the same count
points   15
  0.0  0.0    # 0 corner
  1.0  0.0    # 1
  2.0  0.0    # 2 corner
  2.0  0.5    # 3
  2.0  1.0    # 4 (pent5's corner, tri3's corner)
  2.0  1.5    # 5
  2.0  2.0    # 6 corner
  1.5  2.0    # 7
  1.0  2.0    # 8 (pent5's corner, tri3's corner)
  0.5  2.0    # 9
  0.0  2.0    # 10 corner
  0.0  1.0    # 11
  0.9  0.9    # 12 valence 5
  1.5  1.5    # 13 middle of the glued side
  1.75 1.75   # 14 valence 3
boundary 0 1 2 3 4 5 6 7 8 9 10 11
corners  0 2 6 10
quads    8
  0 1 12 11
  2 3 12 1
  4 13 12 3
  8 9 12 13
  10 11 12 9
  4 5 14 13
  6 7 14 5
  8 13 14 7
chords   6
w  1 1 0 0 0 0
w  0 0 1 1 1 1
w  1 1 0 1 1 0
w  0 0 1 0 0 1
mirror   yes
