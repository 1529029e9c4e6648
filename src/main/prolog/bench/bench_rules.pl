/*  bench_rules.pl -- count the IDB rules a planning goal uses (benchmark support).

    Not a policy module.  The thesis (section 5.4, Fig. 5.4-2) reports the
    number of IDB rules of each policy set (13, 36, 49); we count ours from
    the loaded clauses instead of by hand: every predicate reachable from the
    goal through clause bodies, defined in a module loaded from the
    Policy-Base (an overlay's base folders too), not dynamic (dynamic ones
    are the EDB).
*/
:- module(bench_rules,
          [ bench_rule_count/4      % +Dir, :Goal, -Rules, -Preds
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).

%! bench_rule_count(+Dir, +Goal, -Rules, -Preds) is det.
%  Rules is the number of clauses of the static predicates that Goal
%  (module-qualified, may be a conjunction) can reach and that belong to
%  modules loaded from the Policy-Base folder Dir; Preds is the sorted list
%  of those predicates as M:Name/Arity.
bench_rule_count(Dir, Goal, Rules, Preds) :-
    absolute_file_name(Dir, AbsDir, [file_type(directory)]),
    kbh_loader:kbh_policy_files(AbsDir, Files),
    body_leaves(Goal, user, Leaves),
    walk(Leaves, Files, [], Seen),
    msort(Seen, Preds),
    foldl(add_clauses, Preds, 0, Rules).

add_clauses(M:N/A, R0, R) :-
    functor(H, N, A),
    predicate_property(M:H, number_of_clauses(C)),
    R is R0 + C.

walk([], _, Seen, Seen).
walk([M:G|Gs], Files, Seen0, Seen) :-
    (   callable(G),
        definition(M:G, DM),
        functor(G, N, A),
        \+ memberchk(DM:N/A, Seen0),
        policy_module(DM, Files),
        functor(H, N, A),
        \+ predicate_property(DM:H, dynamic),
        predicate_property(DM:H, number_of_clauses(_))
    ->  findall(L, ( clause(DM:H, B), body_leaves(B, DM, Ls), member(L, Ls) ), New),
        append(New, Gs, Todo),
        walk(Todo, Files, [DM:N/A|Seen0], Seen)
    ;   walk(Gs, Files, Seen0, Seen)
    ).

definition(M:G, DM) :-
    (   predicate_property(M:G, imported_from(IM)) -> DM = IM ; DM = M ).

%  A module of the Policy-Base: one of its files, an overlay's bases' too
%  (kbh_loader:kbh_policy_files/2).
policy_module(M, Files) :-
    module_property(M, file(F)),
    memberchk(F, Files).

% body_leaves(+Body, +Module, -Goals): the called goals of a clause body.
body_leaves(V, _, []) :- var(V), !.
body_leaves(M:G, _, L) :- !, body_leaves(G, M, L).
body_leaves((A,B), M, L) :- !, body_leaves(A, M, LA), body_leaves(B, M, LB), append(LA, LB, L).
body_leaves((A;B), M, L) :- !, body_leaves(A, M, LA), body_leaves(B, M, LB), append(LA, LB, L).
body_leaves((A->B), M, L) :- !, body_leaves(A, M, LA), body_leaves(B, M, LB), append(LA, LB, L).
body_leaves((A*->B), M, L) :- !, body_leaves(A, M, LA), body_leaves(B, M, LB), append(LA, LB, L).
body_leaves(\+ A, M, L) :- !, body_leaves(A, M, L).
body_leaves(_^A, M, L) :- !, body_leaves(A, M, L).
body_leaves(call(A), M, L) :- !, body_leaves(A, M, L).
body_leaves(once(A), M, L) :- !, body_leaves(A, M, L).
body_leaves(forall(A,B), M, L) :- !, body_leaves((A,B), M, L).
body_leaves(findall(_,A,_), M, L) :- !, body_leaves(A, M, L).
body_leaves(setof(_,A,_), M, L) :- !, body_leaves(A, M, L).
body_leaves(bagof(_,A,_), M, L) :- !, body_leaves(A, M, L).
body_leaves(aggregate_all(_,A,_), M, L) :- !, body_leaves(A, M, L).
body_leaves(G, M, [M:G]).
