# hospital-floor.inc - the hospital's floor (Fig. 5.3-1): walls, furniture, places and the
# visitor who walks in it, without a robot.  hospital.world puts the thesis's one robot on it,
# hospital-fleet.world a fleet of two.

# ---- outer walls (entrance door in the west wall, exit door in the lobby's south wall)
wall( pose [ 0 8 0 0 ] size [ 40 0.2 0.8 ] )
wall( pose [ -15 -8 0 0 ] size [ 10 0.2 0.8 ] )
wall( pose [ 6 -8 0 0 ] size [ 28 0.2 0.8 ] )
wall( pose [ -20 -4.4 0 0 ] size [ 0.2 7.2 0.8 ] )
wall( pose [ -20 4.4 0 0 ] size [ 0.2 7.2 0.8 ] )
wall( pose [ 20 0 0 0 ] size [ 0.2 16 0.8 ] )

# ---- the hall's north wall with one doorway per room, and the walls between the north rooms
wall( pose [ -18.7 1.25 0 0 ] size [ 2.6 0.15 0.8 ] )
wall( pose [ -13.375 1.25 0 0 ] size [ 5.25 0.15 0.8 ] )
wall( pose [ -6.7 1.25 0 0 ] size [ 5.3 0.15 0.8 ] )
wall( pose [ 0 1.25 0 0 ] size [ 5.3 0.15 0.8 ] )
wall( pose [ 6.7 1.25 0 0 ] size [ 5.3 0.15 0.8 ] )
wall( pose [ 13.375 1.25 0 0 ] size [ 5.25 0.15 0.8 ] )
wall( pose [ 18.7 1.25 0 0 ] size [ 2.6 0.15 0.8 ] )
wall( pose [ -13.4 4.625 0 0 ] size [ 0.15 6.75 0.8 ] )
wall( pose [ -6.7 4.625 0 0 ] size [ 0.15 6.75 0.8 ] )
wall( pose [ 0 4.625 0 0 ] size [ 0.15 6.75 0.8 ] )
wall( pose [ 6.7 4.625 0 0 ] size [ 0.15 6.75 0.8 ] )
wall( pose [ 13.4 4.625 0 0 ] size [ 0.15 6.75 0.8 ] )

# ---- the hall's south wall (open to the exit lobby between x -11 and -7) and the south rooms
wall( pose [ -18.1 -1.25 0 0 ] size [ 3.8 0.15 0.8 ] )
wall( pose [ -12.9 -1.25 0 0 ] size [ 3.8 0.15 0.8 ] )
wall( pose [ -5.6 -1.25 0 0 ] size [ 2.8 0.15 0.8 ] )
wall( pose [ 0 -1.25 0 0 ] size [ 5.6 0.15 0.8 ] )
wall( pose [ 6.875 -1.25 0 0 ] size [ 5.35 0.15 0.8 ] )
wall( pose [ 13.5 -1.25 0 0 ] size [ 5.1 0.15 0.8 ] )
wall( pose [ 18.725 -1.25 0 0 ] size [ 2.55 0.15 0.8 ] )
wall( pose [ -11 -4.625 0 0 ] size [ 0.15 6.75 0.8 ] )
wall( pose [ -7 -4.625 0 0 ] size [ 0.15 6.75 0.8 ] )
wall( pose [ 0 -4.625 0 0 ] size [ 0.15 6.75 0.8 ] )
wall( pose [ 7 -4.625 0 0 ] size [ 0.15 6.75 0.8 ] )
wall( pose [ 13.5 -4.625 0 0 ] size [ 0.15 6.75 0.8 ] )

# ---- furniture: beds, desks, shelves and tables (static, like walls)
# reception desk, nurses station, ICU beds, lab bench, VIP bed
furniture( pose [ -16.7 6.9 0 0 ] size [ 3 0.8 0.8 ] )
furniture( pose [ -10.05 7 0 0 ] size [ 2.5 0.7 0.8 ] )
furniture( pose [ 1.8 6.85 0 0 ] size [ 0.9 2 0.8 ] )
furniture( pose [ 4.9 6.85 0 0 ] size [ 0.9 2 0.8 ] )
furniture( pose [ 12.8 4.6 0 0 ] size [ 0.8 3 0.8 ] )
furniture( pose [ 18.5 6.85 0 0 ] size [ 0.9 2 0.8 ] )
# drug store shelves, ward beds, dining tables
furniture( pose [ -19.45 -4.6 0 0 ] size [ 0.7 5 0.8 ] )
furniture( pose [ -5.5 -6.85 0 0 ] size [ 0.9 2 0.8 ] )
furniture( pose [ -3.5 -6.85 0 0 ] size [ 0.9 2 0.8 ] )
furniture( pose [ -1.5 -6.85 0 0 ] size [ 0.9 2 0.8 ] )
furniture( pose [ 1.5 -6.85 0 0 ] size [ 0.9 2 0.8 ] )
furniture( pose [ 3.5 -6.85 0 0 ] size [ 0.9 2 0.8 ] )
furniture( pose [ 5.5 -6.85 0 0 ] size [ 0.9 2 0.8 ] )
furniture( pose [ 8.8 -5.6 0 0 ] size [ 1.2 1.2 0.8 ] )
furniture( pose [ 11.7 -5.6 0 0 ] size [ 1.2 1.2 0.8 ] )

# ---- places: rooms (location_name2id of the thesis, Appendix 2)
place( name "receptionRoom" id 105 label "Reception Room" pose [ -16.7 4.2 0 90 ] )
place( name "nursesRoom" id 101 label "Nurses Room" pose [ -10.05 4.2 0 90 ] )
place( name "doctorsRoom" id 102 label "Doctors Room" pose [ -3.35 4.2 0 90 ] )
place( name "intensiveCareUnit" id 106 label "Intensive Care Unit" pose [ 3.35 4.2 0 90 ] )
place( name "diagnosticLab" id 108 label "Diagnostic Lab" pose [ 10.05 4.2 0 90 ] )
place( name "vipCabin" id 111 label "VIP Cabin" pose [ 16.7 4.2 0 90 ] )
place( name "drugStore" id 104 label "Drug Store" pose [ -15.5 -4.2 0 -90 ] )
place( name "femaleWard" id 109 label "Female Ward" pose [ -3.5 -4.2 0 -90 ] )
place( name "maleWard" id 110 label "Male Ward" pose [ 3.5 -4.2 0 -90 ] )
place( name "dinningRoom" id 107 label "Dining Room" pose [ 10.25 -4.2 0 -90 ] )
place( name "supportRoom" id 103 label "Support Room" pose [ 16.75 -4.2 0 -90 ] )

# ---- places: corridor points, and the entrance/exit aliases of 1001/1003
place( name "westCorridorLeft" id 1001 label "West Corridor Left" pose [ -18.5 0 0 0 ] )
place( name "westCorridorMiddle" id 1002 label "West Corridor Middle" pose [ -13.4 0 0 0 ] )
place( name "westCorridorRight" id 1003 label "West Corridor Right" pose [ -9 0 0 0 ] )
place( name "centerCorridorLeft" id 1004 label "Center Corridor Left" pose [ -4.5 0 0 0 ] )
place( name "centerCorridorMiddle" id 1005 label "Center Corridor Middle" pose [ 0 0 0 0 ] )
place( name "centerCorridorRight" id 1006 label "Center Corridor Right" pose [ 4.5 0 0 0 ] )
place( name "eastCorridorLeft" id 1007 label "East Corridor Left" pose [ 9 0 0 0 ] )
place( name "eastCorridorMiddle" id 1008 label "East Corridor Middle" pose [ 13.4 0 0 0 ] )
place( name "eastCorridorRight" id 1009 label "East Corridor Right" pose [ 18.5 0 0 0 ] )
place( name "hospitalEntrance" id 1001 label "Hospital Entrance" pose [ -18.5 0 0 180 ] )
place( name "hospitalExit" id 1003 label "Hospital Exit" pose [ -9 0 0 -90 ] )

# ---- a visitor walks from the exit lobby to the reception and back, again and again,
# crossing the west corridor (a dynamic obstacle for the robot).
person( name "visitor" speed 0.6 loop 1 start_time 30
        route [ -9 -6  -9 0  -16.7 0  -16.7 4  -16.7 0  -9 0 ] )
