% plunit tests for lib/kbh_outcomes.pl
:- begin_tests(kbh_outcomes).

test(thesis_word, M == retry_later) :- kbh_outcomes:outcome_mechanism(retry_after_remaining, 'failure_action/3', M).
test(own_word, M == give_up) :- kbh_outcomes:outcome_mechanism(give_up, 'failure_action/3', M).
test(unknown_word_names_the_predicate, true(sub_string(T, 0, _, _, "failure_action/3 answered 'later'"))) :-
    kbh_outcomes:outcome_mechanism(later, 'failure_action/3', problem(T)).
test(words_sorted, W == [abort_and_return, abort_round, carry_on, done, give_up, retry_after_remaining, retry_later]) :-
    kbh_outcomes:outcome_words(W).

:- end_tests(kbh_outcomes).

% A folder's own word, as its kbh_setting.P would say it.
:- begin_tests(kbh_outcomes_own_words, [setup(assertz(kbh_setting:outcome_means(visit_later, retry_later))),
                                         cleanup(retractall(kbh_setting:outcome_means(_, _)))]).

test(kba_word_names_a_mechanism, M == retry_later) :- kbh_outcomes:outcome_mechanism(visit_later, 'failure_action/3', M).
test(kba_word_to_no_mechanism_says_so, true(sub_string(T, _, _, _, "(outcome_means/2: sleep)"))) :-
    assertz(kbh_setting:outcome_means(nap, sleep)),
    kbh_outcomes:outcome_mechanism(nap, 'failure_action/3', problem(T)).

:- end_tests(kbh_outcomes_own_words).
