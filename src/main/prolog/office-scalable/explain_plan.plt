% plunit tests for explain_plan.P (office)
:- begin_tests(explain_plan, [setup(fixture)]).

fixture :-
    retractall(person_facts:person(_,_,_,_,_,_)),
    forall(member(P, [person(ali,'A. Ali','Director',200404,8406,'Present'), person(kim,'B. Kim','Sr. Res. Scientist',200407,8408,'Present'), person(lee,'C. Lee','Sr. Res. Scientist',200403,8408,'Present'), person(park,'X. Park','Res. Scientist',199103,8410,'Present'), person(smith,'Y. Smith','Res. Scientist',199903,8410,'Present')]), assertz(person_facts:P)),
    retractall(room_facts:room(_)),
    forall(member(R, [8406,8408,8410]), assertz(room_facts:room(R))).

objs(Os) :-
    retractall(object_facts:object(_,_,_,_,_)),
    forall(member(O, Os), assertz(object_facts:O)).

test(case2_lines, Ls == [
    "A. Ali first: urgent object, most senior urgent receiver (policy_urgent_delivery)",
    "A. Ali before C. Lee: Director ranks above Sr. Res. Scientist (senior)",
    "C. Lee before B. Kim: same rank, employed since 200403 before 200407 (senior)",
    "B. Kim before X. Park: Sr. Res. Scientist ranks above Res. Scientist (senior)",
    "X. Park before Y. Smith: same rank, employed since 199103 before 199903 (senior)"]) :-
    objs([object(1,'Mail',kim,0,1), object(2,'Notes',ali,0,1), object(3,'Mail',lee,0,1), object(4,'Notes',smith,0,1), object(5,'CD',park,0,1)]),
    explain_plan:explain_plan(Ls).
test(case3_lines, Ls == [
    "C. Lee first: confidential receiver (policy_confid_delivery)",
    "A. Ali next: urgent object, most senior urgent receiver (policy_urgent_delivery)",
    "A. Ali before B. Kim: Director ranks above Sr. Res. Scientist (senior)",
    "X. Park next: regular object, room 8410 is the nearest remaining from secretaryDesk (policy_regular_delivery)",
    "X. Park before Y. Smith: same room 8410, served in the same visit (distance_nearer)",
    "Room 8408 is visited twice: the confidential hand-over to lee is made alone (one person at a time), and kim's urgent objects follow seniority (ali, Room 8406, first)"]) :-
    objs([object(1,'Notes',smith,0,0), object(2,'Notes',ali,0,1), object(3,'Mail',kim,0,1), object(4,'Fax',lee,1,0), object(5,'Fax',park,0,0), object(6,'Mail',lee,1,0)]),
    explain_plan:explain_plan(Ls).
test(regular_nearer, Ls == [
    "A. Ali first: regular object, room 8406 is the nearest remaining from secretaryDesk (policy_regular_delivery)",
    "A. Ali before X. Park: room 8406 is nearer than room 8410 (distance_nearer)"]) :-
    objs([object(1,'Notes',park,0,0), object(2,'Notes',ali,0,0)]),
    explain_plan:explain_plan(Ls).
test(invalid, Ls == ["request invalid: 3 confidential receivers [ali,kim,lee], only one is allowed (policy_confid_delivery)"]) :-
    objs([object(1,'Mail',kim,1,0), object(2,'Fax',ali,1,0), object(3,'Report',lee,1,1), object(4,'Notes',kim,0,0)]),
    explain_plan:explain_plan(Ls).
test(unknown_receiver_line, Last == "object 2 for x9 not planned: receiver not in person facts (plan_obj_delivery)") :-
    objs([object(1,'Mail',kim,0,1), object(2,'Fax',x9,0,0)]),
    explain_plan:explain_plan(Ls), last(Ls, Last).
% visit_notes/1 lines come last, after the unknown receivers
test(notes_after_unknown, Ls == [
    "C. Lee first: confidential receiver (policy_confid_delivery)",
    "B. Kim next: regular object, room 8408 is the nearest remaining from secretaryDesk (policy_regular_delivery)",
    "object 3 for x9 not planned: receiver not in person facts (plan_obj_delivery)",
    "Room 8408 is visited twice: the confidential hand-over to lee is made alone (one person at a time)"]) :-
    objs([object(1,'Mail',lee,1,0), object(2,'Fax',kim,0,0), object(3,'CD',x9,0,0)]),
    explain_plan:explain_plan(Ls).
test(no_notes_when_rooms_do_not_repeat, Ls == [
    "C. Lee first: urgent object, most senior urgent receiver (policy_urgent_delivery)",
    "C. Lee before X. Park: Sr. Res. Scientist ranks above Res. Scientist (senior)",
    "B. Kim next: regular object, room 8408 is the nearest remaining from secretaryDesk (policy_regular_delivery)"]) :-
    objs([object(1,'Mail',lee,0,1), object(2,'Fax',park,0,1), object(3,'Notes',kim,0,0)]),
    explain_plan:explain_plan(Ls).
% a tie (same rank, same start date) is ordered by staff id, as setof/3 lists the receivers: lee's
% object was entered first, and kim is still named first
test(tie_by_staff_id, Ls == [
    "B. Kim first: urgent object, most senior urgent receiver (policy_urgent_delivery)",
    "B. Kim before C. Lee: same rank and employment start date; by staff id, kim before lee, the order in which setof lists the receivers (senior)"],
     [cleanup(fixture)]) :-
    retract(person_facts:person(lee,N,D,_,R,A)),
    assertz(person_facts:person(lee,N,D,200407,R,A)),
    objs([object(1,'Mail',lee,0,1), object(2,'Notes',kim,0,1)]),
    explain_plan:explain_plan(Ls).
% derived from the facts, not hard-coded: change a designation, the text follows
test(follows_facts, [L2 == "A. Ali before C. Lee: Project Manager ranks above Sr. Res. Scientist (senior)", cleanup(fixture)]) :-
    retract(person_facts:person(ali,N,_,S,R,A)),
    assertz(person_facts:person(ali,N,'Project Manager',S,R,A)),
    objs([object(1,'Mail',lee,0,1), object(2,'Notes',ali,0,1)]),
    explain_plan:explain_plan([_, L2]).

:- end_tests(explain_plan).
