/*  hospital_differential.pl -- print what a hospital Policy-Base answers on
    random hospitals, for comparing two Policy-Base folders.

    swipl src/test/prolog/hospital_differential.pl DIR SEED COUNT

    Loads DIR (one Policy-Base per process: hospital/ and
    hospital-scalable/ have the same module names), generates COUNT
    hospitals from SEED (the same ones in every process: SWI-Prolog's
    random generator is seeded), and prints, per hospital, one line per
    answer of the goals KBH asks.  Two folders give the same policies iff
    their outputs are equal.  The hospitals are built for ties and
    refusals: few users, most of them regular patients, each making
    several requests, whose ids come in random order; some requesters or
    requested-for users are unknown or unranked, some places unknown or
    one place under two names, some services unknown or not allowed, and
    now and then an id is used twice.  Exit 0, or 2 when the folder does
    not load.
*/
:- use_module(library(random)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate)).
:- prolog_load_context(directory, D),
   atom_concat(D, '/../../main/prolog/kbh_loader', L), use_module(L).

:- initialization(main, main).
:- dynamic all_places/1.

main :-
    current_prolog_flag(argv, Argv),
    (   Argv = [Dir, SeedA, CountA], atom_number(SeedA, Seed), atom_number(CountA, Count)
    ->  true
    ;   format(user_error, "usage: swipl hospital_differential.pl DIR SEED COUNT~n", []), halt(2)
    ),
    kbh_load_policy_dir(Dir, Errors),
    (   Errors == [] -> true
    ;   forall(member(E, Errors), format(user_error, "~w~n", [E])), halt(2)
    ),
    findall(L, location_facts:location(L), Places),
    retractall(all_places(_)), assertz(all_places(Places)),
    set_random(seed(Seed)),
    forall(between(1, Count, I), ( random_hospital(Places, H), run_hospital(I, H) )).

% ---------------------------------------------------------------- generation

random_hospital(Places, hospital(Locations, Users, Requests)) :-
    % a place is sometimes missing from location/1
    ( maybe(0.1) -> random_select(_, Places, Locations) ; Locations = Places ),
    random_between(1, 25, NU),
    upto(NU, UIs),
    maplist(random_user, UIs, Users),
    maplist(arg(1), Users, Ids),
    random_between(0, 40, NR),
    upto(NR, RIs0),
    random_permutation(RIs0, RIs),          % ids unrelated to fact order
    maplist(random_request(Ids, Places), RIs, Requests0),
    twice_used_id(Requests0, Requests).

% numlist/3 fails for an empty range
upto(N, Is) :- findall(I, between(1, N, I), Is).

% Half regular patients; 'Day Patient' has no rank; a 'Porter' no rank and
% no category that may request anything.
random_user(N, user(Id, Name, Cat, Class, ward)) :-
    random_member(Cat-Class,
                  [doctor-'Medical Officer', nurse-'Senior Nurse', nurse-'Junior Nurse',
                   patient-'Emergency Patient', patient-'VIP Patient',
                   patient-'Regular Patient', patient-'Regular Patient', patient-'Regular Patient',
                   patient-'Regular Patient', patient-'Regular Patient', patient-'Day Patient',
                   porter-'Porter']),
    format(atom(Id), "u~|~`0t~d~2+", [N]),
    format(atom(Name), "N. ~w", [Id]).

random_request(Ids, Places, RID, service_request(RID, S, By, For, From, To)) :-
    random_member(S, [provideInfo, provideInfo, guidePatient, guidePatient, deliverMedicine,
                      deliverObject, dance]),
    someone(Ids, By),
    ( maybe(0.5) -> For = By ; someone(Ids, For) ),
    place(Places, From),
    ( maybe(0.05) -> To = From ; place(Places, To) ).

someone(Ids, U) :-
    (   maybe(0.04) -> U = x9          % not in user/5
    ;   random_member(U, Ids)
    ).

place(Places, P) :-
    (   maybe(0.03) -> P = kitchen     % not in location/1
    ;   random_member(P, Places)
    ).

% now and then a request gets the id of another one
twice_used_id(Rs, Rs) :- length(Rs, N), N < 2, !.
twice_used_id(Rs, Out) :-
    (   maybe(0.1)
    ->  random_select(service_request(_,S,B,F,Fr,T), Rs, Rest),
        random_member(service_request(Id,_,_,_,_,_), Rest),
        append(Rest, [service_request(Id,S,B,F,Fr,T)], Out)
    ;   Out = Rs
    ).

% ---------------------------------------------------------------- answers

run_hospital(I, hospital(Locations, Users, Requests)) :-
    findall(location(L), member(L, Locations), LocationFacts),
    replace(location_facts, location(_), LocationFacts),
    replace(user_facts, user(_,_,_,_,_), Users),
    replace(service_request_facts, service_request(_,_,_,_,_,_), Requests),
    all_places(Places0),
    subtract(Places0, Locations, Missing),
    format("h ~w: missing places ~q~n", [I, Missing]),
    format("h ~w: users ~q~n", [I, Users]),
    format("h ~w: requests ~q~n", [I, Requests]),
    maplist(arg(1), Requests, RIds), sort(RIds, Distinct),
    length(RIds, NR), length(Distinct, ND), Twice is NR - ND,
    format("h ~w: ids used twice ~w~n", [I, Twice]),
    maplist(arg(1), Users, Ids),
    random_permutation([x8, x9|Ids], Shuffled),
    forall(question(Shuffled, Name, Goal, Answer),
           ( answer(Goal, Answer, Printed),
             format("h ~w: ~w = ~q~n", [I, Name, Printed]) )).

replace(Module, Pattern, Facts) :-
    retractall(Module:Pattern),
    forall(member(F, Facts), assertz(Module:F)).

answer(Goal, Answer, Printed) :-
    catch(( findall(Answer, Goal, As) -> Printed = As ; Printed = failed ),
          E, Printed = raised(E)).

% The goals the KB Planner, the console and the timeline ask
% (HospitalPlanner, HospitalProbe), the refusals with their text, and the
% rewritten helpers on a shuffled input and on every place name.
question(_, sorted_service_request, sorted_service_request:sorted_service_request(A), A).
question(_, service_plan, service_plan:service_plan(A), A).
question(_, service_plan_string, service_plan:service_plan_string(A), A).
question(_, invalid_request, ( sorted_service_request:invalid_request(R, W),
                               sorted_service_request:reason_text(W, T) ), R-W-T).
question(_, requesters, sorted_service_request:requesters(A), A).
question(_, sorted_requesters, sorted_service_request:sorted_requesters(A), A).
question(_, requests, sorted_service_request:requests(A), A).
question(_, requester2cmdLoc, ( sorted_service_request:sorted_requesters(U),
                                sorted_service_request:requester2cmdLoc(U, A) ), A).
% ties: neighbours of one rank among the sorted requesters, whom only
% first come, first served orders
question(_, ties, ( sorted_service_request:sorted_requesters(U),
                    aggregate_all(count, ( nextto(A, B, U), user_priority_policy:user_rank(A, R),
                                           user_priority_policy:user_rank(B, R) ), N) ), N).
question(_, explain_plan, explain_plan:explain_plan(A), A).
question(S, sort_users_by_priority(S), sort_users_by_priority:sort_users_by_priority(S, A), A).
question(_, location_id, ( ( location_facts:location(N) ; member(N, [kitchen, 101, f(x)]) ),
                            findall(Id, location_name2id:location_id(N, Id), Ids) ), N-Ids).
question(_, location_by_id, location_name2id:location_id(N, Id), N-Id).
