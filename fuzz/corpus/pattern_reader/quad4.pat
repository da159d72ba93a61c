# quadflow pattern, format 1 (patterns/README.md)
pattern  quad4
source   seed Figure 2, first pattern: the structured grid of a four-sided face
points   4
  0 0      # 0 corner
  1 0      # 1 corner
  1 1      # 2 corner
  0 1      # 3 corner
boundary 0 1 2 3
corners  0 1 2 3
quads    1
  0 1 2 3
chords   2
w  1 0     # side 1 (0-1): N_1 = s_1
w  0 1     # side 2 (1-2): N_2 = s_2
w  1 0     # side 3 (2-3): N_3 = s_1
w  0 1     # side 4 (3-0): N_4 = s_2
mirror   no
