# office-floor.inc - the office's floor (Fig. 5.2-1): the secretary's office, the corridor, rooms
# 8406, 8408 and 8410, their furniture and places, without a robot.  office.world puts the thesis's
# one robot on it, office-fleet.world a fleet of two.

# ---- the secretary's office (x -7..-1), door to the corridor at y 0
wall( pose [ -7 0 0 0 ] size [ 0.15 8 0.8 ] )
wall( pose [ -4 4 0 0 ] size [ 6 0.15 0.8 ] )
wall( pose [ -4 -4 0 0 ] size [ 6 0.15 0.8 ] )
wall( pose [ -1 -2.35 0 0 ] size [ 0.15 3.3 0.8 ] )
wall( pose [ -1 2.35 0 0 ] size [ 0.15 3.3 0.8 ] )

# ---- the corridor (y -1..1, x -1..19), doors to 8406, 8408, 8410 in its north wall
wall( pose [ 9 -1 0 0 ] size [ 20 0.15 0.8 ] )
wall( pose [ 1.2 1 0 0 ] size [ 4.4 0.15 0.8 ] )
wall( pose [ 7 1 0 0 ] size [ 4.8 0.15 0.8 ] )
wall( pose [ 13 1 0 0 ] size [ 4.8 0.15 0.8 ] )
wall( pose [ 17.8 1 0 0 ] size [ 2.4 0.15 0.8 ] )
wall( pose [ 19 0 0 0 ] size [ 0.15 2 0.8 ] )

# ---- the staff rooms north of the corridor
wall( pose [ 10 7 0 0 ] size [ 18 0.15 0.8 ] )
wall( pose [ 1 4 0 0 ] size [ 0.15 6 0.8 ] )
wall( pose [ 7 4 0 0 ] size [ 0.15 6 0.8 ] )
wall( pose [ 13 4 0 0 ] size [ 0.15 6 0.8 ] )
wall( pose [ 19 4 0 0 ] size [ 0.15 6 0.8 ] )

# ---- furniture: the secretary's desk and one desk per staff room
furniture( pose [ -5 0 0 0 ] size [ 1 2 0.8 ] )
furniture( pose [ 4 6.3 0 0 ] size [ 1.8 0.8 0.8 ] )
furniture( pose [ 10 6.3 0 0 ] size [ 1.8 0.8 0.8 ] )
furniture( pose [ 16 6.3 0 0 ] size [ 1.8 0.8 0.8 ] )

# ---- places
place( name "secretaryDesk" label "Secretary's Desk" pose [ -3.3 0 0 0 ] )
place( name "8406" id 8406 label "Room 8406" pose [ 4 4.3 0 90 ] )
place( name "8408" id 8408 label "Room 8408" pose [ 10 4.3 0 90 ] )
place( name "8410" id 8410 label "Room 8410" pose [ 16 4.3 0 90 ] )
