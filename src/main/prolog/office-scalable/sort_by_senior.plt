% plunit tests for sort_by_senior.P
:- begin_tests(sort_by_senior, [setup(thesis_persons)]).

thesis_persons :-
    retractall(person_facts:person(_,_,_,_,_,_)),
    forall(member(P, [person(ali,'A. Ali','Director',200404,8406,'Present'), person(kim,'B. Kim','Sr. Res. Scientist',200407,8408,'Present'), person(lee,'C. Lee','Sr. Res. Scientist',200403,8408,'Present'), person(park,'X. Park','Res. Scientist',199103,8410,'Present'), person(smith,'Y. Smith','Res. Scientist',199903,8410,'Present')]), assertz(person_facts:P)).

test(case2_seniority, [true(L == [ali,lee,kim,park,smith]), nondet]) :-
    sort_by_senior:sort_by_senior([ali,kim,lee,park,smith], L).
test(reverse_input, [true(L == [ali,lee,kim,park,smith]), nondet]) :-
    sort_by_senior:sort_by_senior([smith,park,kim,lee,ali], L).
test(empty, [true(L == []), nondet]) :- sort_by_senior:sort_by_senior([], L).
test(equal_persons_keep_input_order, [L == [t2,ali,t1], cleanup(thesis_persons), nondet]) :-
    assertz(person_facts:person(t1,'T. One','Director',200404,8406,'Present')),
    assertz(person_facts:person(t2,'T. Two','Director',200404,8406,'Present')),
    sort_by_senior:sort_by_senior([t2,ali,t1], L).


% office-scalable: the keysort gives the thesis's quicksort's order
% (office/sort_by_senior.P, copied here as quicksort_/2) also where the
% quicksort is slow or odd: many equal persons, and persons it cannot
% compare (x9 is not in person/6, joe has no rank), which it sends to the
% junior side of every pivot.
test(many_ties_as_the_quicksort, [L == Q, cleanup(thesis_persons), nondet]) :-
    forall(between(1, 60, I),
           ( format(atom(Id), "t~w", [I]), D is 200401 + I mod 2,
             nth0(R, ['Director', 'Res. Scientist', 'Sr. Res. Scientist'], Des), R =:= I mod 3,
             assertz(person_facts:person(Id, 'T', Des, D, 8406, 'Present')) )),
    findall(Id, ( between(1, 60, I), J is (I * 37) mod 61, format(atom(Id), "t~w", [J]) ), Ids0),
    exclude(==(t0), Ids0, Ids),
    quicksort_(Ids, Q),
    sort_by_senior:sort_by_senior(Ids, L).
test(uncomparable_persons_where_the_quicksort_puts_them, [L == Q, cleanup(thesis_persons), nondet]) :-
    assertz(person_facts:person(joe, 'J. Doe', 'Janitor', 201001, 8410, 'Present')),
    In = [park, x9, kim, joe, ali, smith, x8, lee],
    quicksort_(In, Q),
    sort_by_senior:sort_by_senior(In, L).
test(uncomparable_first_stays_first, L == [x9, ali, kim, park]) :-
    sort_by_senior:sort_by_senior([x9, park, kim, ali], L).

quicksort_([], []).
quicksort_([X|Tail], Sorted) :-
    split_(X, Tail, Small, Big), quicksort_(Small, SortedSmall),
    quicksort_(Big, SortedBig), append(SortedSmall, [X|SortedBig], Sorted).
split_(_, [], [], []).
split_(X, [Y|Tail], [Y|Small], Big) :-
    senior:senior(X, Y, Y), !, split_(X, Tail, Small, Big).
split_(X, [Y|Tail], Small, [Y|Big]) :-
    split_(X, Tail, Small, Big).

:- end_tests(sort_by_senior).
