%  run_tests.pl -- run the Policy-Base plunit tests.
%
%  From the repository root:
%
%  swipl src/main/prolog/run_tests.pl            # office/, office-scalable/, hospital/, hospital-scalable/, examples/hospital-linen/, examples/office-learns-absence/, examples/hospital-senior-nurse/, examples/hospital-emergency/, carehome/, loader and lib/ tests
%  swipl src/main/prolog/run_tests.pl DIR        # only the .plt files of policy DIR (an overlay's and its bases')
%
%  Each policy directory runs in a swipl process of its own (office/ and
%  hospital/ share module names, e.g. explain_plan), started with the same
%  swipl executable.  In a process: DIR is loaded with
%  kbh_loader:kbh_load_policy_dir/2, then every DIR/*.plt is loaded (for
%  an overlay, also each .plt of its bases that it does not replace) and
%  each unit runs.  A base's unit that fails against an overlay which
%  replaces the unit's module or a module it imports is reported as
%  changed by the overlay, not as a failure.
%
%  Exit status 0 only if every policy file loaded without error or
%  warning, every .plt loaded cleanly and all tests passed; 1 otherwise.
%  The last line printed is "run_tests: PASSED ..." or "run_tests: FAILED ...".

:- initialization(main, main).

:- prolog_load_context(directory, D), asserta(user:kbh_prolog_dir(D)).
:- use_module(kbh_loader).
:- use_module(library(plunit)).
:- use_module(library(process)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).

main :-
    current_prolog_flag(argv, Argv),
    (   Argv = []             -> run_all
    ;   Argv = ['--loader']   -> run_loader_tests
    ;   Argv = ['--lib']      -> run_lib_tests
    ;   Argv = [Dir]          -> run_dir(Dir)
    ;   format(user_error, "usage: swipl run_tests.pl [POLICY_DIR]~n", []),
        halt(2)
    ).

%  All: one child process per part; exit 0 iff all children exit 0.
run_all :-
    kbh_prolog_dir(Here),
    directory_file_path(Here, 'office', Office),
    directory_file_path(Here, 'office-scalable', Scalable),
    directory_file_path(Here, 'hospital', Hospital),
    directory_file_path(Here, 'hospital-scalable', HScalable),
    directory_file_path(Here, 'examples/hospital-linen', Linen),
    directory_file_path(Here, 'examples/office-learns-absence', Learns),
    directory_file_path(Here, 'examples/hospital-senior-nurse', Senior),
    directory_file_path(Here, 'examples/hospital-emergency', Emergency),
    directory_file_path(Here, 'carehome', Care),
    maplist(run_child, [Office, Scalable, Hospital, HScalable, Linen, Learns, Senior, Emergency, Care, '--loader', '--lib'], Codes),
    pairs_keys_values(Pairs, [office, 'office-scalable', hospital, 'hospital-scalable', 'hospital-linen', 'office-learns-absence', 'hospital-senior-nurse', 'hospital-emergency', carehome, loader, lib], Codes),
    (   maplist(==(0), Codes)
    ->  format("run_tests: PASSED ~w~n", [Pairs]), halt(0)
    ;   format("run_tests: FAILED ~w~n", [Pairs]), halt(1)
    ).

run_child(Arg, Code) :-
    current_prolog_flag(executable, Exe),
    kbh_prolog_dir(Here),
    directory_file_path(Here, 'run_tests.pl', Script),
    process_create(Exe, [Script, Arg], [process(Pid)]),
    process_wait(Pid, Status),
    (   Status = exit(Code0) -> Code = Code0 ; Code = Status ).

run_dir(Dir0) :-
    absolute_file_name(Dir0, Dir, [file_type(directory), access(read)]),
    kbh_load_policy_dir(Dir, LoadErrors),
    report(Dir, "policy load", LoadErrors),
    % an overlay's own tests, and its bases' tests that it does not replace
    kbh_policy_chain(Dir, Chain, _),
    kbh_chain_files(Chain, plt, Files),
    load_plts(Dir, Files, PltErrors),
    run_units(Dir, Failed, Changed),
    run_and_exit(Dir, LoadErrors, PltErrors, Files, Failed, Changed).

%  Every unit on its own: a base's unit that fails against an overlay
%  which replaces a module the unit's module imports (or the module
%  itself) tests the base's module, not this Policy-Base's: it is
%  reported as changed by the overlay, not as a failure.
run_units(Dir, Failed, Changed) :-
    findall(U, current_test_unit(U, _), Units),
    foldl(run_unit(Dir), Units, []-[], Failed-Changed).

run_unit(Dir, Unit, F0-C0, F-C) :-
    plunit:unit_file(Unit, File), file_directory_name(File, Home),
    (   Home == Dir
    ->  ( run_tests(Unit) -> F = F0 ; F = [Unit|F0] ), C = C0
    ;   % a base's unit: its messages are kept until it is known whether the failure is the overlay's
        setup_call_cleanup(set_test_options([silent(true)]),
                           kbh_collect_messages(( run_tests(Unit) -> Passed = true ; Passed = false ), Messages),
                           set_test_options([silent(false)])),
        (   Passed == true
        ->  F = F0, C = C0
        ;   changed_by_overlay(Dir, Home, File, Touched)
        ->  format("run_tests: ~w: ~w (~w) fails against this overlay, which replaces ~w: a test of the base's module, not a failure~n",
                   [Dir, Unit, File, Touched]),
            F = F0, C = [Unit|C0]
        ;   forall(member(M, Messages), format(user_error, "~w~n", [M])),
            F = [Unit|F0], C = C0
        )
    ).

%  The modules the overlay Dir replaces that the unit's module (named
%  after its .plt file) uses; all it replaces when no module is so named.
changed_by_overlay(Dir, Home, File, Touched) :-
    kbh_replaced_modules(Dir, Home, Replaced),
    file_base_name(File, B), file_name_extension(Subject, _, B),
    module_closure(Subject, Uses),
    ( Uses == [] -> Touched = Replaced ; intersection(Uses, Replaced, Touched) ),
    Touched \== [].

%  Module and the policy modules it imports from, directly or not.
module_closure(Module, Closure) :-
    (   current_module(Module) -> closure_([Module], [], Closure) ; Closure = [] ).

closure_([], Seen, Seen).
closure_([M|Ms], Seen, Closure) :-
    (   memberchk(M, Seen)
    ->  closure_(Ms, Seen, Closure)
    ;   findall(S, ( current_predicate(_, M:H), \+ predicate_property(M:H, built_in),
                     predicate_property(M:H, imported_from(S)), module_property(S, file(SF)),
                     file_name_extension(_, 'P', SF) ), Ss0),
        sort(Ss0, Ss), append(Ms, Ss, Next),
        closure_(Next, [M|Seen], Closure)
    ).

run_loader_tests :-
    kbh_prolog_dir(Here),
    directory_file_path(Here, 'kbh_loader.plt', Plt),
    load_plts(Here, [Plt], PltErrors),
    (   run_tests -> Failed = [] ; Failed = [kbh_loader] ),
    run_and_exit(loader, [], PltErrors, [Plt], Failed, []).

%  The shared library: each lib/*.pl module with its lib/*.plt.
run_lib_tests :-
    kbh_prolog_dir(Here),
    directory_file_path(Here, lib, Lib),
    directory_files(Lib, Es),
    findall(F, ( member(E, Es), file_name_extension(_, pl, E), directory_file_path(Lib, E, F) ), Mods),
    findall(F, ( member(E, Es), file_name_extension(_, plt, E), directory_file_path(Lib, E, F) ), Plts0),
    msort(Plts0, Plts),
    kbh_collect_messages(use_module(Mods), LoadErrors),
    report(Lib, "library load", LoadErrors),
    load_plts(Lib, Plts, PltErrors),
    (   run_tests -> Failed = [] ; Failed = [lib] ),
    run_and_exit(lib, LoadErrors, PltErrors, Plts, Failed, []).

load_plts(Dir, Files, Errors) :-
    kbh_collect_messages(load_files(user:Files, [if(changed)]), Errors),
    report(Dir, "test load", Errors).

run_and_exit(What, LoadErrors, PltErrors, Files, Failed, Changed) :-
    (   Files == []
    ->  format("run_tests: ~w: no .plt files~n", [What]), Ok0 = false
    ;   Ok0 = true
    ),
    length(Changed, NC),
    (   Ok0 == true, Failed == [], LoadErrors == [], PltErrors == []
    ->  (   NC > 0
        ->  format("run_tests: ~w: PASSED (and ~w units of a base changed by the overlay)~n", [What, NC])
        ;   format("run_tests: ~w: PASSED~n", [What])
        ),
        halt(0)
    ;   length(LoadErrors, NL), length(PltErrors, NP),
        format("run_tests: ~w: FAILED (failed units: ~w, policy load errors: ~w, test load errors: ~w)~n",
               [What, Failed, NL, NP]),
        halt(1)
    ).

report(_, _, []) :- !.
report(Dir, What, Errors) :-
    format(user_error, "run_tests: ~w errors in ~w:~n", [What, Dir]),
    forall(member(E, Errors), format(user_error, "  ~w~n", [E])).
