% plunit tests for the learning policy_regular_delivery.P of office-learns-absence
:- begin_tests(learns_absence, [setup(fixture)]).

fixture :-
    retractall(person_facts:person(_,_,_,_,_,_)),
    forall(member(P, [person(ali,'A. Ali','Director',200404,8406,'Present'), person(kim,'B. Kim','Sr. Res. Scientist',200407,8408,'Present'), person(lee,'C. Lee','Sr. Res. Scientist',200403,8408,'Present'), person(park,'X. Park','Res. Scientist',199103,8410,'Present'), person(smith,'Y. Smith','Res. Scientist',199903,8410,'Present')]), assertz(person_facts:P)),
    retractall(room_facts:room(_)),
    forall(member(R, [8406,8408,8410]), assertz(room_facts:room(R))),
    retractall(object_facts:object(_,_,_,_,_)),
    forall(member(O, [object(1,'Mail',kim,0,0), object(2,'Report',park,0,0)]), assertz(object_facts:O)).

memory(Hs) :-
    retractall(memory_facts:recent_hand_over(_,_,_)),
    forall(member(H, Hs), assertz(memory_facts:H)).

test(nothing_remembered_nearest_first, L == [kim,park]) :-
    memory([]),
    policy_regular_delivery:regular_delivery_list(L).
test(absent_in_3_of_3_goes_last, L == [park,kim]) :-
    memory([recent_hand_over(kim,1,absent), recent_hand_over(kim,2,absent), recent_hand_over(kim,3,absent)]),
    policy_regular_delivery:regular_delivery_list(L).
test(absent_in_half_stays, L == [kim,park]) :-
    memory([recent_hand_over(kim,1,absent), recent_hand_over(kim,2,present)]),
    policy_regular_delivery:regular_delivery_list(L).
test(one_absence_is_not_enough, L == [kim,park]) :-
    memory([recent_hand_over(kim,1,absent)]),
    policy_regular_delivery:regular_delivery_list(L).
test(only_recent_rounds_count, L == [kim,park]) :-
    memory([recent_hand_over(kim,1,present), recent_hand_over(kim,2,present), recent_hand_over(kim,3,present),
            recent_hand_over(kim,6,absent), recent_hand_over(kim,7,absent), recent_hand_over(kim,8,absent)]),
    policy_regular_delivery:regular_delivery_list(L).
test(visits_follow, V == [visit(8410,[park]), visit(8408,[kim])]) :-
    memory([recent_hand_over(kim,1,absent), recent_hand_over(kim,2,absent), recent_hand_over(kim,3,absent)]),
    delivery_execution_policy:delivery_visits(V).
test(why_names_the_experience, true) :-
    memory([recent_hand_over(kim,1,absent), recent_hand_over(kim,2,absent), recent_hand_over(kim,3,absent)]),
    explain_plan:explain_plan(Lines),
    once(( member(L, Lines), sub_string(L, _, _, _, "kim was absent in 3 of the last 3 rounds") )).

:- end_tests(learns_absence).
