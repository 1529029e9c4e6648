# kbh.inc - models shared by the KBH worlds (Stage world-file syntax, see README.md)

# Stage's pioneer2dx: 0.44 m x 0.38 m, differential drive (0.5 m/s, 90 deg/s).
# KBH simulates it as a circle of radius 0.25 m with a built-in 180-beam, 8 m laser.
define pioneer2dx position
(
  size [ 0.44 0.38 0.22 ]
)

# A static wall segment: give it a pose [x y 0 yaw] (its centre) and a size [length thickness height].
define wall model
(
  size [ 1 0.15 0.8 ]
)

# Beds, desks, shelves: static obstacles like walls, drawn in a lighter colour.
define furniture model
(
  size [ 1 1 0.8 ]
)
