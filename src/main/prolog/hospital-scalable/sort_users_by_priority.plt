% plunit tests for sort_users_by_priority.P
:- begin_tests(sort_users_by_priority, [setup(users)]).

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

test(by_priority, [true(L == [d01,n01,p01,p03,p02]), nondet]) :-
    sort_users_by_priority:sort_users_by_priority([p02,p03,n01,p01,d01], L).
test(same_rank_keeps_input_order, [true(L == [n01,p05,p02,p04]), nondet]) :-
    sort_users_by_priority:sort_users_by_priority([p05,p02,n01,p04], L).
test(empty, L == []) :- sort_users_by_priority:sort_users_by_priority([], L).

% hospital-scalable: the keysort gives the thesis's quicksort's order
% (hospital/sort_users_by_priority.P, copied here as quicksort_/2), on
% many users of one rank and on users prioritized_user/3 cannot compare
% (x9 not in user/5; u01 a patient of no ranked class).
test(many_of_one_rank_as_the_quicksort, [L == Q, cleanup(users), nondet]) :-
    forall(between(1, 120, I),
           ( format(atom(Id), "t~w", [I]), K is I mod 4,
             nth0(K, ['Regular Patient', 'VIP Patient', 'Regular Patient', 'Emergency Patient'], Class),
             assertz(user_facts:user(Id, 'T', patient, Class, maleWard)) )),
    findall(Id, ( between(1, 120, I), J is 121 - I, format(atom(Id), "t~w", [J]) ), Ids0),
    append(Ids0, [n01, d01, p02, p03], Ids),
    quicksort_(Ids, Q),
    sort_users_by_priority:sort_users_by_priority(Ids, L).
test(uncomparable_users_where_the_quicksort_puts_them, [L == Q, cleanup(users), nondet]) :-
    assertz(user_facts:user(u01, 'U', patient, 'Day Patient', maleWard)),
    In = [p02, x9, p03, u01, d01, p05, x8, n01, p01],
    quicksort_(In, Q),
    sort_users_by_priority:sort_users_by_priority(In, L).
test(uncomparable_first_stays_first, L == [x9, d01, n01, p02]) :-
    sort_users_by_priority:sort_users_by_priority([x9, p02, n01, d01], L).

quicksort_([], []).
quicksort_([X|Tail], Sorted) :-
    split_(X, Tail, Small, Big), quicksort_(Small, SortedSmall),
    quicksort_(Big, SortedBig), append(SortedSmall, [X|SortedBig], Sorted).
split_(_, [], [], []).
split_(X, [Y|Tail], [Y|Small], Big) :-
    user_priority_policy:prioritized_user(X, Y, Y), !, split_(X, Tail, Small, Big).
split_(X, [Y|Tail], Small, [Y|Big]) :-
    split_(X, Tail, Small, Big).

:- end_tests(sort_users_by_priority).
