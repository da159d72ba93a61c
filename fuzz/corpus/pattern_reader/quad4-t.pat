# quadflow pattern, format 1 (patterns/README.md)
pattern  quad4-t
source   quadflow, issue 04: a four-sided face whose sides 1 and 2 are both s_2 segments longer than sides 3 and 4 (one chord turns from side 1 to side 2 around a vertex of valence 3 next to one of valence 5)
points   12
  0.0 0.0     # 0 corner
  1.0 0.0     # 1
  2.0 0.0     # 2
  3.0 0.0     # 3 corner
  3.0 1.0     # 4
  3.0 2.0     # 5
  3.0 3.0     # 6 corner
  1.5 3.0     # 7
  0.0 3.0     # 8 corner
  0.0 1.5     # 9
  1.0 1.6     # 10 valence 5
  2.0 1.0     # 11 valence 3
boundary 0 1 2 3 4 5 6 7 8 9
corners  0 3 6 8
quads    6
  0 1 10 9
  1 2 11 10
  2 3 4 11
  11 4 5 10
  10 5 6 7
  9 10 7 8
chords   5
w  1 1 1 0 0
w  0 1 0 1 1
w  1 0 1 0 0
w  0 0 0 1 1
mirror   yes
