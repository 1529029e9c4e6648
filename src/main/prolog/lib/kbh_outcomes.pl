/*  kbh_outcomes.pl -- the one vocabulary of what becomes of a task on arrival.

    Part of the shared library (src/main/prolog/lib/).  A setting's
    execution-time policies answer a word (failure_action/3,
    handover_failure_action/3); each word names one of KBH's four
    mechanisms, which the Java Service Coordinator carries out:

        done         the task counts as carried out
        give_up      the task fails, and its request with it
        retry_later  the task is tried again after the rest of the round
        abort_round  the robot returns to its start and the rest waits

    The thesis's own words (retry_after_remaining, abort_and_return) and
    carry_on are KBH's too.  A knowledge-base administrator adds a word by
    naming a mechanism in the folder's kbh_setting.P:
        outcome_means(visit_later, retry_later).
*/
:- module(kbh_outcomes, [outcome_mechanism/3, outcome_words/1]).
:- use_module(library(lists)).

%! outcome_word(?Word, ?Mechanism) is nondet.
%  KBH's own words.
outcome_word(done, done).
outcome_word(carry_on, done).
outcome_word(give_up, give_up).
outcome_word(retry_later, retry_later).
outcome_word(retry_after_remaining, retry_later).
outcome_word(abort_round, abort_round).
outcome_word(abort_and_return, abort_round).

%! outcome_words(-Words) is det.
%  KBH's own words, sorted.
outcome_words(Words) :-
    findall(W, outcome_word(W, _), Ws),
    msort(Ws, Words).

%! outcome_mechanism(+Word, +Asked, -Answer) is det.
%  Answer is the mechanism Word names (done, give_up, retry_later,
%  abort_round), through the folder's outcome_means/2 first; or
%  problem(Text) naming the predicate Asked that answered a word that
%  names none.
outcome_mechanism(Word, Asked, Answer) :-
    (   current_predicate(kbh_setting:outcome_means/2),
        kbh_setting:outcome_means(Word, Named)
    ->  true
    ;   Named = Word
    ),
    (   outcome_word(Named, Mechanism)
    ->  Answer = Mechanism
    ;   outcome_words(Words),
        atomic_list_concat(Words, ', ', Listed),
        (   Named == Word
        ->  Via = ""
        ;   format(string(Via), " (outcome_means/2: ~w)", [Named])
        ),
        format(string(Text), "~w answered '~w'~w, which names none of KBH's outcomes (~w); add outcome_means(~w, ONE_OF_THEM) to kbh_setting.P",
               [Asked, Word, Via, Listed, Word]),
        Answer = problem(Text)
    ).
