pattern  unknown
pionts   4
