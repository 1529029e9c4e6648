% plunit tests for lib/kbh_isa.pl
:- begin_tests(kbh_isa).

parent(deliverMedicine, deliverObject).
parent(fetchLinen, deliverObject).
parent(a, b).
parent(b, a).             % a cycle

test(chain_to_the_root, C == [deliverMedicine, deliverObject]) :-
    kbh_isa:isa_chain(plunit_kbh_isa:parent, deliverMedicine, C).
test(no_parent, C == [guidePatient]) :-
    kbh_isa:isa_chain(plunit_kbh_isa:parent, guidePatient, C).
test(cycle_ends_the_chain, C == [a, b]) :-
    kbh_isa:isa_chain(plunit_kbh_isa:parent, a, C).
test(thing_must_be_an_atom, throws(error(instantiation_error, _))) :-
    kbh_isa:isa_chain(plunit_kbh_isa:parent, _, _).

:- end_tests(kbh_isa).
