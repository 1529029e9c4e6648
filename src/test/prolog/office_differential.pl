/*  office_differential.pl -- print what an office Policy-Base answers on
    random knowledge bases, for comparing two Policy-Base folders.

    swipl src/test/prolog/office_differential.pl DIR SEED COUNT

    Loads DIR (one Policy-Base per process: office/ and office-scalable/
    have the same module names), generates COUNT knowledge bases from SEED
    (the same ones in every process: SWI-Prolog's random generator is
    seeded), and prints, per knowledge base, one line per answer of the
    goals KBH asks.  Two folders give the same policies iff their outputs
    are equal.  The knowledge bases are built for ties: few rooms, ranks
    and start dates, so many receivers are equal for a sort; some
    receivers are unknown (not in person/6), absent, unranked ('Janitor')
    or in a room room/1 does not list.  Exit 0, or 2 when the folder does
    not load.
*/
:- use_module(library(random)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- prolog_load_context(directory, D),
   atom_concat(D, '/../../main/prolog/kbh_loader', L), use_module(L).

:- initialization(main, main).

main :-
    current_prolog_flag(argv, Argv),
    (   Argv = [Dir, SeedA, CountA], atom_number(SeedA, Seed), atom_number(CountA, Count)
    ->  true
    ;   format(user_error, "usage: swipl office_differential.pl DIR SEED COUNT~n", []), halt(2)
    ),
    kbh_load_policy_dir(Dir, Errors),
    (   Errors == [] -> true
    ;   forall(member(E, Errors), format(user_error, "~w~n", [E])), halt(2)
    ),
    set_random(seed(Seed)),
    forall(between(1, Count, I), ( random_kb(KB), run_kb(I, KB) )).

% ---------------------------------------------------------------- generation

random_kb(kb(Rooms, Persons, Objects)) :-
    random_between(1, 4, NR),
    numlist(1, NR, RIs), maplist(room_number, RIs, AllRooms),
    % a room of the persons is sometimes missing from room/1
    ( maybe(0.15), NR > 1 -> AllRooms = [_|Rooms] ; Rooms = AllRooms ),
    random_between(0, 30, NP),
    upto(NP, PIs),
    random_permutation(PIs, Ids),       % ids unrelated to the order made
    random_between(1, 3, NDates),
    maplist(random_person(AllRooms, NDates), Ids, Persons),
    random_between(0, 40, NO),
    maplist(person_id, Persons, PersonIds),
    confid_mode(PersonIds, Confid),
    upto(NO, OIs),
    maplist(random_object(PersonIds, Confid), OIs, Objects).

% numlist/3 fails for an empty range
upto(N, Is) :- findall(I, between(1, N, I), Is).

room_number(I, R) :- R is 8404 + 2 * I.

person_id(P, Id) :- arg(1, P, Id).

random_person(Rooms, NDates, N, person(Id, Name, Des, Date, Room, Att)) :-
    format(atom(Id), "p~|~`0t~d~3+", [N]),
    format(atom(Name), "N. ~w", [Id]),
    random_member(Des, ['Project Manager', 'Director', 'Sr. Res. Scientist', 'Sr. Res. Scientist',
                        'Res. Scientist', 'Res. Scientist', 'Res. Scientist', 'Janitor']),
    random_between(1, NDates, D), Date is 200000 + D,
    random_member(Room, Rooms),
    ( maybe(0.2) -> Att = 'Absent' ; Att = 'Present' ).

% none: no confidential object; one(R): all to R; many: to anybody
confid_mode(Ids, Mode) :-
    random(X),
    (   X < 0.3 -> Mode = none
    ;   X < 0.85, Ids \== [] -> random_member(R, Ids), Mode = one(R)
    ;   Mode = many
    ).

random_object(Ids, Confid, N, object(N, Cat, Rcvr, C, U)) :-
    random_member(Cat, ['Mail', 'Fax', 'Notes', 'CD']),
    receiver(Ids, Rcvr0),
    confidential(Confid, Rcvr0, Rcvr, C),
    ( maybe(0.4) -> U = 1 ; U = 0 ).

receiver(Ids, R) :-
    (   ( Ids == [] ; maybe(0.05) )
    ->  random_between(1, 3, K), format(atom(R), "x~w", [K])   % not in person/6
    ;   random_member(R, Ids)
    ).

confidential(none, R, R, 0).
confidential(one(C), R0, R, Flag) :-
    ( maybe(0.2) -> R = C, Flag = 1 ; R = R0, Flag = 0 ).
confidential(many, R, R, Flag) :-
    ( maybe(0.2) -> Flag = 1 ; Flag = 0 ).

% ---------------------------------------------------------------- answers

run_kb(I, kb(Rooms, Persons, Objects)) :-
    findall(room(R), member(R, Rooms), RoomFacts),
    replace(room_facts, room(_), RoomFacts),
    replace(person_facts, person(_,_,_,_,_,_), Persons),
    replace(object_facts, object(_,_,_,_,_), Objects),
    format("kb ~w: rooms ~q~n", [I, Rooms]),
    format("kb ~w: persons ~q~n", [I, Persons]),
    format("kb ~w: objects ~q~n", [I, Objects]),
    maplist(person_id, Persons, Ids),
    random_permutation(['x1', 'x2'|Ids], Shuffled),
    forall(question(Shuffled, Name, Goal, Answer),
           ( answer(Goal, Answer, Printed),
             format("kb ~w: ~w = ~q~n", [I, Name, Printed]) )).

replace(Module, Pattern, Facts) :-
    retractall(Module:Pattern),
    forall(member(F, Facts), assertz(Module:F)).

answer(Goal, Answer, Printed) :-
    catch(( findall(Answer, Goal, As) -> Printed = As ; Printed = failed ),
          E, Printed = raised(E)).

% The goals the KB Planner, the console and the timeline ask (OfficePlanner,
% PlannerProbe), and the two sorts on a shuffled input with unknown persons.
question(_, confid_rcvr_set, policy_confid_delivery:confid_rcvr_set(A), A).
question(_, confid_delivery, policy_confid_delivery:confid_delivery(A), A).
question(_, urgent_delivery_list, policy_urgent_delivery:urgent_delivery_list(A), A).
question(_, regular_delivery_list, policy_regular_delivery:regular_delivery_list(A), A).
question(_, confid_delivery_list, plan_obj_delivery:confid_delivery_list(A), A).
question(_, urgent_list_added, plan_obj_delivery:urgent_list_added(A), A).
question(_, delivery_list, plan_obj_delivery:delivery_list(A), A).
question(_, delivery_location, plan_obj_delivery:delivery_location(A), A).
question(_, unknown_receiver, plan_obj_delivery:unknown_receiver(O, R), O-R).
question(_, unranked_receiver, plan_obj_delivery:unranked_receiver(R, D), R-D).
question(_, plan_obj_delivery, with_output_to(string(S), plan_obj_delivery:plan_obj_delivery), S).
question(_, delivery_visits, delivery_execution_policy:delivery_visits(A), A).
question(_, visit_notes, delivery_execution_policy:visit_notes(A), A).
question(_, plan_refusal, ( delivery_execution_policy:plan_refusal(R),
                            delivery_execution_policy:refusal_text(R, T) ), R-T).
question(_, explain_plan, explain_plan:explain_plan(A), A).
question(S, sort_by_senior(S), sort_by_senior:sort_by_senior(S, A), A).
question(S, sort_by_distance(S), sort_by_distance:sort_by_distance(S, A), A).
question(S, remove_duplicates, ( append(S, S, SS), kbh_lists:remove_duplicates(SS, A) ), A).
