% plunit tests for sort_by_distance.P
:- begin_tests(sort_by_distance, [setup(fixture)]).

fixture :-
    retractall(person_facts:person(_,_,_,_,_,_)),
    forall(member(P, [person(ali,'A. Ali','Director',200404,8406,'Present'), person(kim,'B. Kim','Sr. Res. Scientist',200407,8408,'Present'), person(lee,'C. Lee','Sr. Res. Scientist',200403,8408,'Present'), person(park,'X. Park','Res. Scientist',199103,8410,'Present'), person(smith,'Y. Smith','Res. Scientist',199903,8410,'Present')]), assertz(person_facts:P)),
    retractall(room_facts:room(_)),
    forall(member(R, [8406,8408,8410]), assertz(room_facts:room(R))).

test(nearest_first_same_room_together_in_input_order,
     [true(L == [ali,lee,kim,smith,park]), nondet]) :-
    sort_by_distance:sort_by_distance([smith,lee,park,ali,kim], L).
test(setof_order, [true(L == [ali,kim,lee,park,smith]), nondet]) :-
    sort_by_distance:sort_by_distance([ali,kim,lee,park,smith], L).
test(empty, [true(L == []), nondet]) :- sort_by_distance:sort_by_distance([], L).


% office-scalable: the keysort gives the thesis's quicksort's order
% (office/sort_by_distance.P, copied here as quicksort_/2), also with
% persons it cannot compare: x9 (not in person/6) and joe (room 8412, not
% in room/1) go to the far side of every pivot.
test(uncomparable_persons_where_the_quicksort_puts_them, [L == Q, cleanup(fixture), nondet]) :-
    assertz(person_facts:person(joe, 'J. Doe', 'Janitor', 201001, 8412, 'Present')),
    In = [park, x9, kim, joe, smith, ali, x8, lee],
    quicksort_(In, Q),
    sort_by_distance:sort_by_distance(In, L).
test(many_in_one_room_as_the_quicksort, [L == Q, cleanup(fixture), nondet]) :-
    forall(between(1, 90, I),
           ( format(atom(Id), "t~w", [I]), R is 8406 + 2 * (I mod 3),
             assertz(person_facts:person(Id, 'T', 'Res. Scientist', 200001, R, 'Present')) )),
    findall(Id, ( between(1, 90, I), format(atom(Id), "t~w", [I]) ), Ids),
    quicksort_(Ids, Q),
    sort_by_distance:sort_by_distance(Ids, L).
test(uncomparable_first_stays_first, L == [x9, ali, kim, park]) :-
    sort_by_distance:sort_by_distance([x9, park, kim, ali], L).

quicksort_([], []).
quicksort_([X|Tail], Sorted) :-
    split_(X, Tail, Small, Big), quicksort_(Small, SortedSmall),
    quicksort_(Big, SortedBig), append(SortedSmall, [X|SortedBig], Sorted).
split_(_, [], [], []).
split_(X, [Y|Tail], [Y|Small], Big) :-
    distance_nearer:distance_nearer(X, Y, Y), !, split_(X, Tail, Small, Big).
split_(X, [Y|Tail], Small, [Y|Big]) :-
    split_(X, Tail, Small, Big).

:- end_tests(sort_by_distance).
