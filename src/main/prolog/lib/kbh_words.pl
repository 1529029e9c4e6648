/*  kbh_words.pl -- English lists in the sentences a policy says.

    Part of the shared library (src/main/prolog/lib/): how a list is said
    ("A, B, and C"; the first 20 "and 5 more") is mechanism, not
    knowledge; policy modules import it ("import and_list/2 from
    kbh_words.") and keep only what the sentence says.
*/
:- module(kbh_words, [and_list/2, listed/2]).
:- use_module(library(lists)).

%! and_list(+Texts, -Text) is det.
%  "A", "A, and B", "A, B, and C".
and_list([A], A) :- !.
and_list([A, B], T) :- !, format(string(T), "~w, and ~w", [A, B]).
and_list([A|As], T) :- and_list(As, T1), format(string(T), "~w, ~w", [A, T1]).

%! listed(+Xs, -Text) is det.
%  The first 20 of a list, comma-separated, and how many more: a refusal
%  is one line a person reads, not the whole person database.
listed(Xs, Text) :-
    length(Xs, N),
    (   N =< 20
    ->  atomic_list_concat(Xs, ', ', Text)
    ;   length(First, 20), append(First, _, Xs),
        atomic_list_concat(First, ', ', Shown),
        More is N - 20,
        format(atom(Text), "~w and ~D more", [Shown, More])
    ).
