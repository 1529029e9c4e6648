% plunit tests for location_name2id.P
:- begin_tests(location_name2id, [setup(fixture)]).

users :-
    retractall(user_facts:user(_,_,_,_,_)),
    forall(member(U, [user(d01,'A. Matin',doctor,'Medical Officer',doctorsRoom),
                      user(n01,'A. Mim',nurse,'Senior Nurse',nursesRoom),
                      user(p01,'A. Kim',patient,'Emergency Patient',intensiveCareUnit),
                      user(p02,'B. Park',patient,'Regular Patient',femaleWard),
                      user(p03,'C. Lee',patient,'VIP Patient',vipCabin),
                      user(p04,'D. Roy',patient,'Regular Patient',maleWard),
                      user(p05,'E. Das',patient,'Regular Patient',femaleWard)]),
           assertz(user_facts:U)).

fixture :-
    users,
    retractall(location_facts:location(_)),
    forall(member(L, [nursesRoom,doctorsRoom,supportRoom,drugStore,receptionRoom,
                      intensiveCareUnit,dinningRoom,diagnosticLab,femaleWard,maleWard,
                      vipCabin,westCorridorLeft,hospitalEntrance,westCorridorMiddle,
                      westCorridorRight,hospitalExit,centerCorridorLeft,
                      centerCorridorMiddle,centerCorridorRight,eastCorridorLeft,
                      eastCorridorMiddle,eastCorridorRight]),
           assertz(location_facts:location(L))).

reqs(Rs) :-
    retractall(service_request_facts:service_request(_,_,_,_,_,_)),
    forall(member(R, Rs), assertz(service_request_facts:R)).

% thesis 5.3.2 sample requests
thesis_requests([service_request(1,guidePatient,p01,p03,westCorridorLeft,maleWard),
                 service_request(2,deliverMedicine,p02,p01,nursesRoom,femaleWard),
                 service_request(3,provideInfo,p04,p04,maleWard,nursesRoom),
                 service_request(4,deliverMedicine,n01,p03,nursesRoom,maleWard)]).
% thesis 5.3.4 phase 1: a patient's provideInfo, then a nurse's deliverMedicine
phase1([service_request(1,provideInfo,p02,p04,femaleWard,maleWard),
        service_request(2,deliverMedicine,n01,p02,nursesRoom,femaleWard)]).
% phase 2: the doctor's guidePatient arrives
phase2(Rs) :- phase1(R1), append(R1, [service_request(3,guidePatient,d01,p03,doctorsRoom,vipCabin)], Rs).

test(rooms, Ids == [101,102,109,110,111]) :-
    findall(I, (member(N,[nursesRoom,doctorsRoom,femaleWard,maleWard,vipCabin]), once(location_name2id:location_id(N,I))), Ids).
test(aliases, Ids == [1001,1001,1003,1003]) :-
    findall(I, (member(N,[westCorridorLeft,hospitalEntrance,westCorridorRight,hospitalExit]), once(location_name2id:location_id(N,I))), Ids).
test(corridors, Ids == [1002,1004,1005,1006,1007,1008,1009]) :-
    findall(I, (member(N,[westCorridorMiddle,centerCorridorLeft,centerCorridorMiddle,centerCorridorRight,eastCorridorLeft,eastCorridorMiddle,eastCorridorRight]), once(location_name2id:location_id(N,I))), Ids).
test(every_location_has_one_id, Bad == []) :-
    findall(N, (location_facts:location(N), \+ aggregate_all(count, location_name2id:location_id(N,_), 1)), Bad).
test(unknown, [fail]) :- location_name2id:location_id(kitchen, _).
test(alias_needs_location_fact, [fail, cleanup(fixture)]) :-
    retract(location_facts:location(hospitalExit)),
    location_name2id:location_id(hospitalExit, _).

% hospital-scalable: the name table answers as the thesis's clauses
% (by_id_/2 here), name by name, and the thesis's clauses answer when the
% name is unbound.
test(table_as_the_thesis_clauses, Bad == []) :-
    findall(N, location_facts:location(N), Ns),
    findall(N-T-C, ( member(N, [kitchen, 1001, f(x)|Ns]),
                     findall(I, location_name2id:location_id(N, I), T),
                     findall(I, location_name2id:by_id_(N, I), C), T \== C ), Bad).
test(by_id_unchanged, L == [westCorridorLeft, hospitalEntrance]) :-
    findall(N, location_name2id:location_id(N, 1001), L).
test(name_without_location_fact, [fail, cleanup(fixture)]) :-
    retract(location_facts:location(drugStore)),
    location_name2id:location_id(drugStore, _).

:- end_tests(location_name2id).
