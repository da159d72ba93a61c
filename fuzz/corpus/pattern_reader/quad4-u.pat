# quadflow pattern, format 1 (patterns/README.md)
pattern  quad4-u
source   quadflow, issue 04: a four-sided face whose side 1 has 2 s_2 more segments than side 3 (a chord turning back to side 1), two vertices of valence 3 and two of valence 5
points   16
  0.0  0.0    # 0 corner
  0.9  0.0    # 1
  1.6  0.0    # 2
  2.4  0.0    # 3
  3.1  0.0    # 4
  4.0  0.0    # 5 corner
  4.0  1.5    # 6
  4.0  3.0    # 7 corner
  2.75 3.0    # 8
  1.25 3.0    # 9
  0.0  3.0    # 10 corner
  0.0  1.5    # 11
  1.25 1.6    # 12 valence 5
  2.75 1.6    # 13 valence 5
  1.6  1.0    # 14 valence 3
  2.4  1.0    # 15 valence 3
boundary 0 1 2 3 4 5 6 7 8 9 10 11
corners  0 5 7 10
quads    9
  0 1 12 11
  11 12 9 10
  1 2 14 12
  2 3 15 14
  3 4 13 15
  4 5 6 13
  14 15 13 12
  12 13 8 9
  13 6 7 8
chords   6
w  1 2 1 1 0 0
w  0 0 0 0 1 1
w  1 0 1 1 0 0
w  0 0 0 0 1 1
mirror   no
