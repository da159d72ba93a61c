# quadflow pattern, format 1 (patterns/README.md)
pattern  oct8
source   quadflow, issue 21: four pent5 around a vertex of valence 4, an eight-cornered face (a rectangle with its corners cut)
points   33
  0.0000 0.0000    # 0 centre, valence 4
  0.4619 0.0000    # 1 interior, between the centre and side
  0.9239 0.0000    # 2 middle of a long side
  0.3536 0.3536    # 3 valence 5
  0.9239 0.1913
  0.9239 0.3827    # 5 corner
  0.6533 0.6533    # 6 middle of a short side
  0.3827 0.9239    # 7 corner
  0.1913 0.9239
  0.0000 0.4619    # 9 interior, between the centre and side
  0.0000 0.9239    # 10 middle of a long side
  -0.3536 0.3536    # 11 valence 5
  -0.1913 0.9239
  -0.3827 0.9239    # 13 corner
  -0.6533 0.6533    # 14 middle of a short side
  -0.9239 0.3827    # 15 corner
  -0.9239 0.1913
  -0.4619 0.0000    # 17 interior, between the centre and side
  -0.9239 0.0000    # 18 middle of a long side
  -0.3536 -0.3536    # 19 valence 5
  -0.9239 -0.1913
  -0.9239 -0.3827    # 21 corner
  -0.6533 -0.6533    # 22 middle of a short side
  -0.3827 -0.9239    # 23 corner
  -0.1913 -0.9239
  0.0000 -0.4619    # 25 interior, between the centre and side
  0.0000 -0.9239    # 26 middle of a long side
  0.3536 -0.3536    # 27 valence 5
  0.1913 -0.9239
  0.3827 -0.9239    # 29 corner
  0.6533 -0.6533    # 30 middle of a short side
  0.9239 -0.3827    # 31 corner
  0.9239 -0.1913
boundary 2 4 5 6 7 8 10 12 13 14 15 16 18 20 21 22 23 24 26 28 29 30 31 32
corners  5 7 13 15 21 23 29 31
quads    20
  0 1 3 9
  2 4 3 1
  5 6 3 4
  7 8 3 6
  10 9 3 8
  0 9 11 17
  10 12 11 9
  13 14 11 12
  15 16 11 14
  18 17 11 16
  0 17 19 25
  18 20 19 17
  21 22 19 20
  23 24 19 22
  26 25 19 24
  0 25 27 1
  26 28 27 25
  29 30 27 28
  31 32 27 30
  2 1 27 32
chords   12
w  1 1 0 0 0 0 0 0 0 0 0 0
w  0 0 1 1 1 1 0 0 0 0 0 0
w  0 1 0 0 0 0 1 0 0 0 0 0
w  0 0 0 0 0 1 0 1 1 1 0 0
w  0 0 0 0 0 0 1 0 0 0 1 0
w  0 0 0 1 1 0 0 0 0 1 0 1
w  1 0 0 0 0 0 0 0 0 0 1 0
w  0 0 1 0 0 0 0 1 1 0 0 1
mirror   no
