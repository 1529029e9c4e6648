:- begin_tests(kbh_edb).
:- dynamic user:edb_test_fact/1.

user:edb_test_fact(kept).

test(facts_in_place_while_asked, [L == [a, b]]) :-
    kbh_edb:with_facts(user:edb_test_fact/1, [edb_test_fact(a), edb_test_fact(b)], findall(X, user:edb_test_fact(X), L)).

test(facts_put_back_after_success, [L == [kept]]) :-
    kbh_edb:with_facts(user:edb_test_fact/1, [edb_test_fact(a)], true),
    findall(X, user:edb_test_fact(X), L).

test(facts_put_back_after_failure, [L == [kept]]) :-
    \+ kbh_edb:with_facts(user:edb_test_fact/1, [edb_test_fact(a)], fail),
    findall(X, user:edb_test_fact(X), L).

test(facts_put_back_after_error, [L == [kept]]) :-
    catch(kbh_edb:with_facts(user:edb_test_fact/1, [edb_test_fact(a)], throw(stop)), stop, true),
    findall(X, user:edb_test_fact(X), L).

:- end_tests(kbh_edb).
