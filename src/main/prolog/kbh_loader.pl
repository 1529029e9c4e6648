/*  kbh_loader.pl -- load a Policy-Base directory (XSB .P modules) into
    SWI-Prolog and report every load error and warning.

    Not a policy: plain SWI-Prolog module used by the KB Planner (through
    JPL) and by run_tests.pl.

    Usage:
        ?- use_module('src/main/prolog/kbh_loader').
        ?- kbh_load_policy_dir('src/main/prolog/office', Errors).
        Errors = [].

    Each Foo.P file becomes module `Foo` (SWI-Prolog's XSB dialect names
    the module after the file).  Loading a second directory into the same
    process works only if its module names do not clash with those already
    loaded (office/ and hospital/ both have explain_plan.P and kbh_lists.P,
    so load one scenario per process; run_tests.pl starts one swipl per
    directory).  Loading the same directory twice is harmless (files already
    loaded are not reloaded unless changed).
*/
:- module(kbh_loader,
          [ kbh_load_policy_dir/2,      % +Dir, -Errors
            kbh_policy_files/2,         % +Dir, -AbsFiles
            kbh_policy_chain/3,         % +Dir, -Chain, -Errors
            kbh_chain_files/3,          % +Chain, +Extension, -AbsFiles
            kbh_policy_file/3,          % +Dir, +FileName, -AbsFile
            kbh_replaced_modules/3,     % +Dir, +BaseDir, -Modules
            kbh_collect_messages/2,     % :Goal, -Errors
            kbh_set_directive_time_limit/1, % +Seconds
            kbh_load_guarded/3,         % +Files, +If, -Errors
            kbh_undefined_calls/2       % +Dir, -Errors
          ]).
:- meta_predicate kbh_collect_messages(0, -).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(error)).
:- use_module(library(time)).
:- use_module(library(pairs)).

:- dynamic collecting/1, collected/2.   % collecting(Id), collected(Id, String)

%  A policy file's own goals (:- Goal. that is not a declaration) run
%  guarded, with the file and line: an exception or a failure is reported,
%  output is kept off the caller's stdout (a --json run), halt is refused
%  (a Policy-Base must not end KBH), and a goal that runs past the
%  directive time limit is stopped.  The goals are recorded while the
%  files load and run, in load order, once load_files/2 has returned:
%  SWI-Prolog 9 delivers no signal while load_files/2 runs a directive
%  (not even one of initialization/1), so neither call_with_time_limit/2's
%  alarm nor SIGTERM would stop a loop there.  Declarations (export,
%  dynamic, op, ...) still run at once.  So a Policy-Base's goal sees every
%  file loaded, but no load context (prolog_load_context/2 fails in it).

:- dynamic loading_policy/1.       % loading_policy(Id): a Policy-Base is loading
:- dynamic pending_directive/4.     % pending_directive(Id, M:Goal, File, Line)
:- dynamic halt_refused/0.          % the running goal's halt was refused
:- dynamic running_directive/2.     % running_directive(File, Line): the goal now running
:- dynamic directive_time_limit/1.  % seconds; set by the KB Planner
directive_time_limit(2).

%! kbh_set_directive_time_limit(+Seconds) is det.
%  The limit on each of a Policy-Base's own goals while it loads.
kbh_set_directive_time_limit(Seconds) :-
    must_be(positive_integer_or_float, Seconds),
    retractall(directive_time_limit(_)),
    assertz(directive_time_limit(Seconds)).

error:has_type(positive_integer_or_float, X) :- number(X), X > 0.

:- multifile user:term_expansion/2.
:- dynamic user:term_expansion/2.
user:term_expansion((:- Goal), (:- kbh_loader:defer_directive(Id, M:Goal, File, Line))) :-
    loading_policy(Id),
    nonvar(Goal),
    \+ declaration(Goal),
    prolog_load_context(module, M),
    source_location(File, Line).

declaration(Goal) :-
    functor(Goal, Name, _),
    memberchk(Name, [export, import, dynamic, table, module, use_module, ensure_loaded, op,
                     discontiguous, multifile, index, mode, hilog, local, thread_shared,
                     thread_private, compiler_options, document_export, document_import,
                     ldoption, initialization, set_prolog_flag, style_check, meta_predicate,
                     % these shape what the rest of the file compiles to (plunit's units, ...)
                     begin_tests, end_tests, include, reexport, expects_dialect, encoding,
                     license, public, non_terminal, det, create_prolog_flag]).

defer_directive(Id, Goal, File, Line) :-
    assertz(pending_directive(Id, Goal, File, Line)).

%  Runs the goals recorded under Id, each once, in load order.
run_deferred_directives(Id) :-
    forall(retract(pending_directive(Id, Goal, File, Line)),
           setup_call_cleanup(asserta(running_directive(File, Line)),
                              guarded_directive(Goal, File, Line),
                              ( retractall(running_directive(_, _)), retractall(halt_refused) ))).

guarded_directive(Goal, File, Line) :-
    directive_time_limit(Limit),
    catch(with_output_to(string(Out),
                         (call_with_time_limit(Limit, Goal) -> Ok = true ; Ok = false)),
          E, true),
    (   nonvar(E)
    ->  directive_error(E, Why), note(File, Line, error, Why)
    ;   Ok == false, \+ retract(halt_refused)
    ->  note(File, Line, warning, "the directive failed")
    ;   true
    ),
    (   nonvar(Out), Out \== ""
    ->  split_string(Out, "", "\n ", [Shown]),
        format(string(W), "the directive printed ~q; a Policy-Base's output is not shown", [Shown]),
        note(File, Line, warning, W)
    ;   true
    ).

directive_error(unwind(halt(_)), "the directive called halt; a Policy-Base may not end KBH") :- !.
directive_error(time_limit_exceeded, Why) :- !,
    directive_time_limit(Limit),
    format(string(Why), "the directive ran past the time limit of ~w s and was stopped", [Limit]).
directive_error(E, Why) :-
    (   catch('$messages':translate_message(E, Lines, []), _, fail),
        Lines \= [],
        \+ ( Lines = [Fmt-_|_], atomic(Fmt), sub_atom(Fmt, _, _, _, 'Unknown') )
    ->  with_output_to(string(T), print_message_lines(current_output, '', Lines)),
        split_string(T, "", "\n ", [Why0]),
        format(string(Why), "the directive raised: ~w", [Why0])
    ;   format(string(Why), "the directive raised ~q", [E])
    ).

note(File, Line, Kind, Why) :-
    collecting(Id), !,
    format(string(S), "~w:~w: ~w: ~w", [File, Line, Kind, Why]),
    assertz(collected(Id, S)).
note(_, _, _, _).

%  halt/0 called from a policy goal deeper down: cancelled while loading.
:- at_halt(kbh_loader:refuse_halt_while_loading).
refuse_halt_while_loading :-
    collecting(Id), !,
    (   ( running_directive(File, Line) -> true ; source_location(File, Line) )
    ->  format(string(S), "~w:~w: error: a directive called halt; a Policy-Base may not end KBH", [File, Line])
    ;   S = "error: a directive called halt; a Policy-Base may not end KBH"
    ),
    assertz(collected(Id, S)),
    assertz(halt_refused),
    cancel_halt('a Policy-Base may not end KBH').
refuse_halt_while_loading.

%  ---------------------------------------------------------------- overlays
%
%  A Policy-Base folder may be an overlay: its kbh_folder.P names the
%  folder it builds on, base('../hospital'), and it holds only the modules
%  it adds or replaces.  Its Policy-Base is then its own modules and every
%  module of the base (and of the base's base, ...) it does not replace,
%  and every "import ... from m" of any of them resolves to that one set:
%  a replaced module is replaced for the base's modules too.  After the
%  chain, src/main/prolog/lib/ holds the shared library (mechanism a
%  policy imports, not knowledge).  kbh_folder.P is read, never loaded.

%! kbh_policy_chain(+Dir, -Chain, -Errors) is det.
%  Chain is [Dir, Base, BaseOfBase, ...] as absolute folders, Dir first.
%  Errors names each fault of a kbh_folder.P ("File:Line: error: ...");
%  the chain stops at a fault.
kbh_policy_chain(Dir, Chain, Errors) :-
    must_be(atom, Dir),
    absolute_file_name(Dir, AbsDir, [file_type(directory), access(read)]),
    chain_from(AbsDir, [], Chain, Errors).

chain_from(Dir, Seen, [Dir|Rest], Errors) :-
    directory_file_path(Dir, 'kbh_folder.P', Spec),
    (   \+ exists_file(Spec)
    ->  Rest = [], Errors = []
    ;   folder_base(Spec, Base, Line, Errors0),
        (   Errors0 \== []
        ->  Rest = [], Errors = Errors0
        ;   memberchk(Base, [Dir|Seen])
        ->  format(string(E), "~w:~w: error: base ~w makes a cycle of overlays", [Spec, Line, Base]),
            Rest = [], Errors = [E]
        ;   chain_from(Base, [Dir|Seen], Rest, Errors)
        )
    ).

%  The one base/1 fact of a kbh_folder.P, as an absolute folder.
folder_base(Spec, Base, Line, Errors) :-
    file_directory_name(Spec, Here),
    catch(setup_call_cleanup(open(Spec, read, In),
                             folder_terms(In, Terms),
                             close(In)),
          E, ( message_to_codes_(E, S), Terms = error(S) )),
    (   Terms = error(S0)
    ->  format(string(S), "~w: ~w", [Spec, S0]), Errors = [S], Line = 0
    ;   Terms = [base(Rel)-Line]
    ->  (   ( atom(Rel) ; string(Rel) ),
            absolute_file_name(Rel, Base, [relative_to(Here), file_type(directory),
                                           access(read), file_errors(fail)])
        ->  Errors = []
        ;   format(string(S), "~w:~w: error: base(~q) is no folder (relative to ~w)", [Spec, Line, Rel, Here]),
            Errors = [S]
        )
    ;   format(string(S), "~w:1: error: kbh_folder.P holds one fact, base('FOLDER'): the folder this one builds on",
               [Spec]),
        Errors = [S], Line = 1
    ).

folder_terms(In, Terms) :-
    read_term(In, T, [term_position(P)]),
    (   T == end_of_file
    ->  Terms = []
    ;   stream_position_data(line_count, P, L),
        Terms = [T-L|More],
        folder_terms(In, More)
    ).

%! kbh_policy_files(+Dir, -AbsFiles) is det.
%  Absolute paths of the .P modules of the Policy-Base of Dir, sorted by
%  name: Dir's own, and for an overlay each module of its base chain that
%  no folder nearer Dir replaces.  Throws when a kbh_folder.P is faulty.
kbh_policy_files(Dir, Files) :-
    chain_or_throw(Dir, Chain),
    chain_files(Chain, 'P', Files).

chain_or_throw(Dir, Chain) :-
    kbh_policy_chain(Dir, Chain, Errors),
    (   Errors = [E|_] -> throw(error(domain_error(policy_folder, Dir), context(_, E))) ; true ).

%! kbh_chain_files(+Chain, +Ext, -AbsFiles) is det.
%  The files of extension Ext ('P', plt) along a chain of folders, sorted
%  by name, the nearest folder's winning where two have one of a name.
kbh_chain_files(Chain, Ext, Files) :-
    chain_files(Chain, Ext, Files).

chain_files(Chain, Ext, Files) :-
    findall(Name-File,
            ( nth1(I, Chain, D), directory_files(D, Entries), member(Name, Entries),
              file_name_extension(_, Ext, Name), Name \== 'kbh_folder.P',
              \+ ( nth1(J, Chain, Nearer), J < I, directory_file_path(Nearer, Name, F0), exists_file(F0) ),
              directory_file_path(D, Name, File) ),
            Pairs0),
    msort(Pairs0, Pairs),
    pairs_values(Pairs, Files).

%! kbh_policy_file(+Dir, +FileName, -AbsFile) is semidet.
%  The file FileName (e.g. 'kbh_setting.P', 'user_facts.P') of the
%  Policy-Base of Dir: Dir's own, else its base chain's nearest.
kbh_policy_file(Dir, Name, File) :-
    chain_or_throw(Dir, Chain),
    member(D, Chain), directory_file_path(D, Name, File), exists_file(File), !.

%! kbh_replaced_modules(+Dir, +BaseDir, -Modules) is det.
%  The modules whose file in the Policy-Base of Dir is not the one in
%  that of BaseDir (an overlay's replacements and additions), sorted.
kbh_replaced_modules(Dir, BaseDir, Modules) :-
    kbh_policy_files(Dir, Mine),
    kbh_policy_files(BaseDir, Theirs),
    findall(M, ( member(F, Mine), \+ memberchk(F, Theirs), file_base_name(F, B),
                 file_name_extension(M, _, B) ), Ms),
    sort(Ms, Modules).

%  The shared library's modules (src/main/prolog/lib/*.pl) by name.
lib_module(Module, Path) :-
    module_property(kbh_loader, file(Me)),
    file_directory_name(Me, Here),
    directory_file_path(Here, lib, Lib),
    exists_directory(Lib),
    directory_files(Lib, Entries),
    member(E, Entries),
    file_name_extension(Module, pl, E),
    directory_file_path(Lib, Module, Path).

%  While a Policy-Base loads, "import P from m" of a module of its set
%  (or of the shared library) names that module's file, so that an
%  overlay's module is the one imported wherever the import is written.
%  SWI-Prolog's XSB emulation moves a file's imports to its head and
%  resolves each through xsb:mapped__module/2 (XSB name -> ours) before
%  it looks beside the importing file: KBH maps every module of the set
%  to its file for the time of the load.
:- use_module(library(dialect/xsb), []).

map_policy_modules(Id, Files) :-
    forall(( member(F, Files), file_name_extension(Path, _, F), file_base_name(Path, M) ),
           map_module(Id, M, Path)),
    forall(( lib_module(M, Path), \+ xsb:mapped__module(M, _) ), map_module(Id, M, Path)).

map_module(Id, M, Path) :-
    assertz(policy_module(Id, M)),
    asserta(xsb:mapped__module(M, Path)).

unmap_policy_modules(Id) :-
    forall(retract(policy_module(Id, M)), retract(xsb:mapped__module(M, _))).

:- dynamic policy_module/2.        % policy_module(Id, Module): mapped while Id loads

%! kbh_load_policy_dir(+Dir, -Errors) is det.
%  Loads every .P file of Dir under the XSB dialect, all in one
%  load_files/2 call (imports between the modules load the imported file
%  first, from the importing file's own directory, so no dependency order
%  is needed).  Errors is the list of error and warning messages raised
%  while loading, each a string "File:Line: Kind: message" (File:Line of
%  the clause being loaded when the position is not known otherwise);
%  [] when all is clean.  The messages are not printed.
kbh_load_policy_dir(Dir, Errors) :-
    kbh_policy_chain(Dir, Chain, ChainErrors),
    chain_files(Chain, 'P', Files),
    (   ChainErrors \== []
    ->  Errors = ChainErrors
    ;   Files == []
    ->  format(string(E), "~w: no .P policy files in this directory", [Dir]),
        Errors = [E]
    ;   kbh_load_guarded(Files, changed, Errors)
    ).

%! kbh_load_guarded(+Files, +If, -Errors) is det.
%  Loads Files as a Policy-Base (load_files/2 option if(If)), their own
%  goals recorded while loading and run guarded afterwards (see above).
kbh_load_guarded(Files, If, Errors) :-
    gensym(kbh_policy_, Id),
    setup_call_cleanup(
        ( asserta(loading_policy(Id)), map_policy_modules(Id, Files) ),
        kbh_collect_messages(
            ( load_files(Files, [dialect(xsb), imports([]), if(If)]),
              retractall(loading_policy(Id)),
              run_deferred_directives(Id) ),
            Errors),
        ( retractall(loading_policy(Id)), retractall(pending_directive(Id, _, _, _)),
          unmap_policy_modules(Id) )).

%! kbh_undefined_calls(+Dir, -Errors) is det.
%  Errors names each clause of the loaded Policy-Base of Dir that calls a
%  predicate no module defines, with the clause's file and line, as
%  "File:Line: error: ..." (a plan would otherwise stop with "unknown
%  procedure", naming neither).  Walking the code costs about 0.1 s, so
%  the KB Planner asks only when such a call has happened, and kbh doctor
%  always.
kbh_undefined_calls(Dir, Errors) :-
    kbh_policy_files(Dir, Files),
    findall(M, ( member(F, Files), module_property(M, file(F)) ), Ms0),
    sort(Ms0, Ms),
    use_module(library(prolog_codewalk)),
    kbh_collect_messages(
        % one walk per module: prolog_walk_code/1 of 9.0.4 takes module(M), one at a time (an
        % unknown modules(Ms) option was ignored, and every module of the process was walked)
        forall(member(M, Ms),
               prolog_walk_code([undefined(trace), module(M), on_trace(kbh_loader:undefined_call),
                                 source(false), infer_meta_predicates(false)])),
        Errors).

:- public undefined_call/3.
undefined_call(Callee, Caller, Where) :-
    strip_module(Callee, CM, CG), functor(CG, CN, CA),
    strip_module(Caller, _, RG), functor(RG, RN, RA),
    (   clause_ref(Where, Ref),
        clause_property(Ref, file(File)), clause_property(Ref, line_count(Line))
    ->  true
    ;   File = '?', Line = 0
    ),
    format(string(Why), "~w/~w calls ~w:~w/~w, which no module of the Policy-Base defines or imports",
           [RN, RA, CM, CN, CA]),
    note(File, Line, error, Why).

clause_ref(clause_term_position(Ref, _), Ref).
clause_ref(clause(Ref), Ref).

%! kbh_collect_messages(:Goal, -Errors) is det.
%  Runs Goal once; Errors are the error and warning messages printed
%  meanwhile (not printed), as strings "File:Line: Kind: message", plus
%  an exception Goal raised, or a line saying it failed.
kbh_collect_messages(Goal, Errors) :-
    gensym(kbh_load_, Id),
    setup_call_cleanup(
        asserta(collecting(Id)),
        catch(( call(Goal) -> true
              ; format(string(F), "goal failed: ~q", [Goal]),
                assertz(collected(Id, F)) ),
              Ex, record_exception(Id, Ex)),
        retractall(collecting(Id))),
    findall(S, retract(collected(Id, S)), Errors).

record_exception(Id, Ex) :-
    message_to_codes_(Ex, S),
    assertz(collected(Id, S)).

:- multifile user:message_hook/3.
user:message_hook(Term, Kind, Lines) :-
    memberchk(Kind, [error, warning]),
    collecting(Id), !,
    message_location(Term, Loc),
    with_output_to(string(Msg), print_message_lines(current_output, '', Lines)),
    split_string(Msg, "", "\n ", [Msg1]),
    format(string(S), "~w~w: ~w", [Loc, Kind, Msg1]),
    assertz(collected(Id, S)).

message_location(Term, Loc) :-
    (   Term = undefined_export(M, Name/Arity), module_property(M, file(File))
    ->  export_line(File, Name/Arity, Line)     % the module's file, not the one loading when it is checked
    ;   sub_term(file(File, Line, _, _), Term), atomic(File), integer(Line)
    ->  true
    ;   sub_term(stream(_, Line, _, _), Term), integer(Line),
        source_location(File, _)
    ->  true
    ;   source_location(File, Line)
    ->  true
    ;   prolog_load_context(file, File), File = File, Line = '?'
    ->  true
    ;   File = none
    ),
    (   File == none
    ->  Loc = ""
    ;   format(string(Loc), "~w:~w: ", [File, Line])
    ).

%  The first line of File that names Name/Arity (its export list), else 1.
export_line(File, Name/Arity, Line) :-
    format(string(PI), "~w/~w", [Name, Arity]),
    catch(read_file_to_string(File, Text, []), _, Text = ""),
    split_string(Text, "\n", "", Lines),
    (   nth1(Line, Lines, L), sub_string(L, _, _, _, PI)
    ->  true
    ;   Line = 1
    ).

message_to_codes_(Ex, S) :-
    message_to_codes(Ex, _, Codes), !,
    string_codes(S0, Codes),
    format(string(S), "error: ~w", [S0]).
message_to_codes_(Ex, S) :-
    format(string(S), "error: ~q", [Ex]).

message_to_codes(Term, Kind, Codes) :-
    Kind = error,
    '$messages':translate_message(Term, Lines, []),
    with_output_to(codes(Codes), print_message_lines(current_output, '', Lines)).
