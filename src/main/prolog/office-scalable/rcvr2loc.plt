% plunit tests for rcvr2loc.P
:- begin_tests(rcvr2loc, [setup(fixture)]).

fixture :-
    retractall(person_facts:person(_,_,_,_,_,_)),
    forall(member(P, [person(ali,'A. Ali','Director',200404,8406,'Present'), person(kim,'B. Kim','Sr. Res. Scientist',200407,8408,'Present'), person(lee,'C. Lee','Sr. Res. Scientist',200403,8408,'Present'), person(park,'X. Park','Res. Scientist',199103,8410,'Present'), person(smith,'Y. Smith','Res. Scientist',199903,8410,'Present')]), assertz(person_facts:P)),
    retractall(room_facts:room(_)),
    forall(member(R, [8406,8408,8410]), assertz(room_facts:room(R))).

objs(Os) :-
    retractall(object_facts:object(_,_,_,_,_)),
    forall(member(O, Os), assertz(object_facts:O)).

test(rooms_in_order_duplicates_kept, L == [8410,8406,8408,8408]) :-
    rcvr2loc:rcvr2loc([park,ali,kim,lee], L).
test(unknown_receiver_fails, [fail]) :- rcvr2loc:rcvr2loc([ali,x9], _).

:- end_tests(rcvr2loc).
