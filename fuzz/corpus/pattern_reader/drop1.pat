# quadflow pattern, format 1 (patterns/README.md)
pattern  drop1
source   seed Figure 2, the one-corner pattern (a drop): lens2 on a refined tri3, three vertices of valence 3
points   14
  0.0 -2.2    # 0 the corner
  1.2 -1.0    # 1
  1.5  0.0    # 2
  1.0  1.2    # 3
 -1.0  1.2    # 4
 -1.5  0.0    # 5
 -1.3 -0.7    # 6
 -0.7 -1.5    # 7
  0.5  0.0    # 8
 -0.5  0.0    # 9
 -0.5 -0.7    # 10 valence 3
  0.4 -0.9    # 11
 -0.5  0.6    # 12 valence 3
  0.5  0.6    # 13 valence 3
boundary 0 1 2 3 4 5 6 7
corners  0
quads    9
  9 8 13 12
  5 9 12 4
  12 13 3 4
  8 2 3 13
  2 8 11 1
  8 9 10 11
  5 6 10 9
  0 1 11 7
  7 11 10 6
chords   4
w  2 2 2 2     # the whole loop, from the corner: N = 2 (s_1 + s_2 + s_3 + s_4)
mirror   no
