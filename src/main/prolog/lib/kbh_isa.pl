/*  kbh_isa.pl -- is-a chains over a Policy-Base's is_a/2 facts.

    Part of the shared library (src/main/prolog/lib/): mechanism that a
    Task-Procedure Base imports ("import isa_chain/3 from kbh_isa."); the
    is_a/2 facts, the knowledge, stay in the policy module.
*/
:- module(kbh_isa, [isa_chain/3]).
:- use_module(library(error)).
:- use_module(library(lists)).

:- meta_predicate isa_chain(2, +, -).

%! isa_chain(:IsA, +Thing, -Chain) is det.
%  Chain is [Thing, Parent, GrandParent, ...] following call(IsA, X, P)
%  (the first parent of each); [Thing] when it has none.  Stops at a
%  thing already in the chain, so a cycle in the facts ends the chain
%  instead of looping (kbh check reports the cycle).
isa_chain(IsA, Thing, Chain) :-
    must_be(atom, Thing),
    chain_(IsA, Thing, [Thing], Chain), !.

chain_(IsA, X, Seen, [X|Chain]) :-
    call(IsA, X, P), \+ memberchk(P, Seen), !,
    chain_(IsA, P, [P|Seen], Chain).
chain_(_, X, _, [X]).
