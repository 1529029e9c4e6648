/*  kbh_edb.pl -- the facts of one question travel with the question.

    Part of the shared library (src/main/prolog/lib/): mechanism, not
    knowledge.  A setting's contract (setting_contract.P) is asked with the
    requests as arguments; the thesis's modules read them as EDB facts
    (service_request/6, object/5), so each question puts them in place for
    itself and puts back what was there, whatever the goal does.  The EDB
    is no scratch pad that the last question left behind.
*/
:- module(kbh_edb, [with_facts/3]).
:- meta_predicate with_facts(+, +, 0).

%! with_facts(+Module:NameArity, +Facts:list, :Goal) is semidet.
%  Asks Goal once with Module:Name/Arity being Facts, in order, and puts
%  back the facts it had before, whether Goal succeeds, fails, raises or
%  is stopped at its time limit.
with_facts(Module:Name/Arity, Facts, Goal) :-
    functor(Head, Name, Arity),
    findall(Head, Module:Head, Before),
    setup_call_cleanup(replace(Module, Head, Facts),
                       once(Goal),
                       replace(Module, Head, Before)).

replace(Module, Head, Facts) :-
    retractall(Module:Head),
    forall(member(F, Facts), assertz(Module:F)).
