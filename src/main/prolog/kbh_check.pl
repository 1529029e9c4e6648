/*  kbh_check.pl -- check a Policy-Base folder for the slips a
    knowledge-base administrator (KBA) makes while editing it, before they
    reach the staff: `kbh check --kb DIR` and `kbh doctor` run it in a
    swipl process of its own (one folder per process: folders share module
    names).  Not a policy.

    Usage (what kbh/planner/check/PolicyBaseChecker runs):
        swipl -g "use_module('src/main/prolog/kbh_check'),
                  kbh_check_print('src/main/prolog/hospital', requests,
                                  [user_facts:user/5, ...], 2)" -t halt

    Prints one line per finding, "File:Line: error|warning: message" (File
    absolute), "missing: Module:Name/Arity" for each predicate of KBH's
    contract that no module defines, and "checked: N" (the number of
    module files) last.  The checks, in this order:

      - syntax (once loaded: the files are read with their modules'
        operators): every file read again term by term; a clause without
        its final '.' is named at its own line, not where the reader gave up;
      - loading (kbh_loader:kbh_load_policy_dir/2) and calls to predicates
        no module defines (kbh_loader:kbh_undefined_calls/2);
      - the contract: what Java calls (the list given);
      - a fact nothing reads whose name is one or two edits from a known
        one ("did you mean service/1?");
      - cycles: is_a/2, and who is served before whom (the priority rule);
      - the catalogue: a service without a task procedure, or one nobody
        may request; a user category without a rank, or one no access rule
        names while they name its neighbours;
      - termination: every exported predicate its mode comment lets a
        caller ask with fresh variables, under a time limit; one that does
        not finish is named by the rule that loops (the profiler's
        busiest), at its file and line.

    The folder's files come only from kbh_loader:kbh_policy_files/2, so an
    overlay folder is checked with the modules it takes from its base.
*/
:- module(kbh_check, [kbh_check_dir/5, kbh_check_print/4, kbh_loop_site/3]).
:- meta_predicate kbh_loop_site(+, 0, -).
:- use_module(kbh_loader).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(ugraphs)).
:- use_module(library(time)).
:- use_module(library(prolog_codewalk)).
:- use_module(library(statistics)).

:- dynamic found/4.          % found(File, Line, Kind, Text)
:- dynamic missing/1.        % missing(Module:Name/Arity)
:- dynamic called/3.         % called(Module, Name, Arity): a call in the folder's code
:- dynamic time_limit/1.     % time_limit(Seconds): on each goal the checks ask
:- dynamic gave_up/0.        % a goal the checks asked ran past the limit

%! kbh_check_print(+Dir, +Contract, +Required, +Seconds) is det.
%  Runs kbh_check_dir/5 and prints its findings (see the header).
kbh_check_print(Dir, Contract, Required, Seconds) :-
    kbh_check_dir(Dir, Contract, Required, Seconds, Findings),
    forall(member(F, Findings), print_finding(F)),
    kbh_policy_files(Dir, Files),
    length(Files, N),
    format("checked: ~w~n", [N]).

print_finding(missing(PI)) :-
    format("missing: ~q~n", [PI]).
print_finding(found(File, Line, Kind, Text)) :-
    split_string(Text, "\n", " ", Parts),
    atomic_list_concat(Parts, ' ', OneLine),
    format("~w:~w: ~w: ~w~n", [File, Line, Kind, OneLine]).

%! kbh_check_dir(+Dir, +Contract, +Required, +Seconds, -Findings) is det.
%  Contract is requests, objects or none (kbh_setting.P's
%  planning_contract/1); Required the Module:Name/Arity terms KBH calls;
%  Seconds the limit on each exported predicate.  Findings are
%  found(File, Line, Kind, Text) (Kind error or warning) and missing(PI),
%  in the order of the checks.
kbh_check_dir(Dir, Contract, Required, Seconds, Findings) :-
    retractall(found(_, _, _, _)), retractall(missing(_)), retractall(gave_up),
    retractall(time_limit(_)), assertz(time_limit(Seconds)),
    kbh_policy_files(Dir, Files),
    kbh_load_policy_dir(Dir, LoadErrors),
    modules_of(Files, Ms),
    forall(member(F, Files), syntax_check(F, Ms)),
    % The reader's own syntax messages name where it gave up: syntax_check/2 named the real line.
    exclude([S]>>sub_string(S, _, _, _, "Syntax error"), LoadErrors, Others),
    forall(member(S, Others), loader_finding(S)),
    kbh_undefined_calls(Dir, Undefined),
    forall(member(S, Undefined), loader_finding(S)),
    forall(( member(PI, Required), \+ current_predicate(PI) ), assertz(missing(PI))),
    guarded(walk_calls(Ms)),
    forall(member(M, Ms), guarded(unread_names(M, Files, Required))),
    guarded(isa_cycles),
    guarded(priority_cycles(Contract)),
    guarded(services_without_procedure),
    guarded(unranked_categories(Contract)),
    guarded(unnamed_categories(Contract)),
    guarded(unrequestable_services(Contract)),
    forall(member(M, Ms), guarded(exported_goals_end(M, Ms, Seconds))),
    findall(missing(PI), missing(PI), Missing),
    findall(found(F, L, K, T), found(F, L, K, T), Found0),
    list_to_set(Found0, Found),
    append(Missing, Found, Findings).

%  A check that a broken folder makes fail or raise an error is left out:
%  what broke it has been named (an undefined predicate, a syntax error);
%  when nothing has, the check's own failure is the finding.
:- meta_predicate guarded(0).
guarded(Check) :-
    catch(( call(Check) -> true ; E = failed ), E, true),
    (   var(E) -> true
    ;   found(_, _, error, _) -> true
    ;   message_text(E, Why),
        note('', 0, error, "kbh check could not finish ~q: ~w", [Check, Why])
    ).

modules_of(Files, Ms) :-
    findall(M, ( member(F, Files), module_property(M, file(F)) ), Ms0),
    sort(Ms0, Ms).

note(File, Line, Kind, Fmt, Args) :-
    format(string(Text), Fmt, Args),
    assertz(found(File, Line, Kind, Text)).

%  "File:Line: kind: message" of kbh_loader, taken apart ("kind:
%  message" when the loader knew no place).
loader_finding(S) :-
    (   member(Kind, [error, warning]),
        format(string(Sep), ": ~w: ", [Kind]),
        sub_string(S, B, _, A, Sep)
    ->  sub_string(S, 0, B, _, Where),
        sub_string(S, _, A, 0, Text),
        (   sub_string(Where, C, 1, After, ":"), After > 0,
            sub_string(Where, _, After, 0, Line), \+ sub_string(Line, _, _, _, ":")
        ->  sub_string(Where, 0, C, _, File)
        ;   File = Where, Line = 0
        ),
        assertz(found(File, Line, Kind, Text))
    ;   member(Kind, [error, warning]),
        format(string(Pre), "~w: ", [Kind]),
        string_concat(Pre, Text, S)
    ->  assertz(found('', 0, Kind, Text))
    ;   assertz(found('', 0, error, S))
    ).

% ---------------------------------------------------------------------
% Syntax: the line where a clause really breaks
% ---------------------------------------------------------------------

%  Reads File again term by term with the operators of its module (the
%  XSB dialect's import/export/from are module-local).  A clause that
%  lacks its '.' runs on into the next one and the reader gives up where
%  the two no longer parse as one, lines later (after the comments in
%  between); so the text of a failed read is searched for a line that
%  ends a clause, followed by a line that starts a new one at column 0.
syntax_check(File, Ms) :-
    (   module_property(M, file(File)) -> true ; Ms = [M|_] -> true ; M = user ),
    read_file_to_string(File, Text, []),
    setup_call_cleanup(open(File, read, S), read_terms(S, File, M, Text), close(S)).

read_terms(S, File, M, Text) :-
    char_count(S, Start),
    catch(read_term(S, T, [module(M), syntax_errors(error)]), E, true),
    char_count(S, End),
    (   nonvar(E)
    ->  syntax_finding(E, File, Text, Start, End),
        ( End > Start -> read_terms(S, File, M, Text) ; true )
    ;   T == end_of_file
    ->  true
    ;   read_terms(S, File, M, Text)
    ).

char_count(S, C) :-
    stream_property(S, position(P)),
    stream_position_data(char_count, P, C).

syntax_finding(error(syntax_error(What), Where), File, Text, Start, End) :- !,
    (   ( Where = file(_, ELine, _, _) ; Where = stream(_, ELine, _, _) ) -> true ; ELine = 0 ),
    string_length(Text, TextLength),
    Len is max(0, min(End, TextLength) - Start),
    sub_string(Text, Start, Len, _, Chunk),
    sub_string(Text, 0, Start, _, Before),
    split_string(Before, "\n", "", BeforeLines),
    length(BeforeLines, FirstLine),
    split_string(Chunk, "\n", "", Lines),
    (   missing_full_stop(Lines, FirstLine, Broken, Next)
    ->  note(File, Broken, error, "syntax error: this clause does not end with '.', so the clause on line ~w is read as part of it (the reader gave up at line ~w)", [Next, ELine])
    ;   reader_words(What, Words),
        note(File, ELine, error, "syntax error: ~w", [Words])
    ).
syntax_finding(E, File, _, _, _) :-
    message_text(E, Why),
    note(File, 1, error, "the file cannot be read: ~w", [Why]).

%  Broken: the last code line before a line (Next) that starts a clause
%  at column 0, when Broken does not end as a clause goes on (',', '(',
%  an operator ...).  The first line of the chunk starts the failed term.
missing_full_stop(Lines, FirstLine, Broken, Next) :-
    code_lines(Lines, FirstLine, Code),
    Code = [_|_],
    append(_, [B-Prev, N-Line|_], Code0), Code0 = Code,
    clause_start(Line),
    \+ goes_on(Prev),
    Broken = B, Next = N, !.

code_lines([], _, []).
code_lines([L|Ls], N, Code) :-
    N1 is N + 1,
    strip_comment(L, C),
    (   C == "" -> Code = Rest ; Code = [N-C|Rest] ),
    code_lines(Ls, N1, Rest).

%  The line without a % comment (outside quotes) and trailing layout.
strip_comment(Line, Code) :-
    string_codes(Line, Cs),
    drop_comment(Cs, none, Kept),
    string_codes(S, Kept),
    split_string(S, "", " \t\r", [Code0]),
    (   sub_string(Line, 0, 1, _, F), memberchk(F, [" ", "\t"]), Code0 \== ""
    ->  string_concat(" ", Code0, Code)     % keep that it is indented
    ;   Code = Code0
    ).

drop_comment([], _, []).
drop_comment([0'%|_], none, []) :- !.
drop_comment([C|Cs], Q, [C|Ks]) :-
    (   memberchk(C, [0'', 0'", 0'`])
    ->  ( Q == none -> Q1 = C ; Q == C -> Q1 = none ; Q1 = Q )
    ;   Q1 = Q
    ),
    drop_comment(Cs, Q1, Ks).

clause_start(Line) :-
    (   sub_string(Line, 0, 2, _, ":-")
    ->  true
    ;   sub_string(Line, 0, 1, _, F), string_code(1, F, C), code_type(C, lower)
    ).

goes_on(Line) :-
    sub_string(Line, _, 1, 0, Last),
    sub_string(",([{|;=+-*/\\<>:&^@#~?", _, 1, _, Last).

reader_words(What, Words) :-
    (   atom(What) -> atomic_list_concat(Parts, '_', What), atomic_list_concat(Parts, ' ', Words)
    ;   format(string(Words), "~q", [What])
    ).

message_text(E, Text) :-
    (   catch(message_to_codes(E, Codes), _, fail)
    ->  string_codes(Text, Codes)
    ;   format(string(Text), "~q", [E])
    ).

message_to_codes(E, Codes) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(codes(Codes), print_message_lines(current_output, '', Lines)).

% ---------------------------------------------------------------------
% Names nothing reads: a typo in a fact's name
% ---------------------------------------------------------------------

%  Every call in the folder's code, resolved to the module that defines
%  the callee (the XSB imports link the modules).
walk_calls(Ms) :-
    retractall(called(_, _, _)),
    forall(member(M, Ms),
           prolog_walk_code([trace_reference(_), on_trace(kbh_check:note_call), module(M),
                             source(false)])).

:- public note_call/3.
note_call(Callee, _Caller, _Where) :-
    strip_module(Callee, M0, G),
    callable(G),
    functor(G, N, A),
    (   predicate_property(M0:G, imported_from(M)) -> true ; M = M0 ),
    (   called(M, N, A) -> true ; assertz(called(M, N, A)) ).

%  Facts of M that no clause calls, M does not export and KBH does not
%  call are knowledge that never counts; when their name is one or two
%  edits from a name M knows (same arity), they are the KBA's typo of
%  that name: `sevice(deliverSpecimen).` adds no service.  Rules nothing
%  calls are left alone: they are helpers left over (the thesis's
%  requesterID/1 beside requestID/1), not a slip in a name.
unread_names(M, Files, Required) :-
    (   module_property(M, exports(Exports)) -> true ; Exports = [] ),
    forall(( local_predicate(M, Files, N, A, File, Line),
             functor(H, N, A), predicate_property(M:H, number_of_rules(0)),
             \+ read_by_someone(M, N, A, Exports, Required),
             nearest_known(M, N, A, Exports, Required, Known) ),
           note(File, Line, error, "~w/~w is defined here, but nothing reads it: did you mean ~w/~w?",
                [N, A, Known, A])).

local_predicate(M, Files, N, A, File, Line) :-
    current_predicate(M:N/A),
    functor(H, N, A),
    \+ predicate_property(M:H, imported_from(_)),
    predicate_property(M:H, number_of_clauses(C)), C > 0,
    predicate_property(M:H, file(File)), memberchk(File, Files),
    predicate_property(M:H, line_count(Line)).

read_by_someone(M, N, A, Exports, Required) :-
    (   called(M, N, A)
    ;   memberchk(N/A, Exports)
    ;   memberchk(M:N/A, Required)
    ), !.

%  The names M knows: what it exports, imports, reads, and what it calls
%  (also when nothing defines it), and what KBH calls in it.
nearest_known(M, N, A, Exports, Required, Known) :-
    findall(K, known_name(M, A, Exports, Required, K), Ks0),
    sort(Ks0, Ks),
    findall(D-K, ( member(K, Ks), K \== N, levenshtein(N, K, D), D =< 2 ), Near),
    keysort(Near, [_-Known|_]).

known_name(_, A, Exports, _, K) :- member(K/A, Exports).
known_name(M, A, _, Required, K) :- member(M:K/A, Required).
known_name(M, A, _, _, K) :- called(M, K, A).
known_name(M, A, _, _, K) :-
    predicate_property(M:H, imported_from(_)), functor(H, K, A).

%! levenshtein(+A, +B, -D) is det.
%  D is the number of one-character insertions, deletions and changes
%  that make atom A into atom B.
levenshtein(A, B, D) :-
    atom_codes(A, As), atom_codes(B, Bs),
    length(Bs, LB), numlist(0, LB, Row0),
    foldl(lev_row(Bs), As, Row0, Row),
    last(Row, D).

lev_row(Bs, Ca, [P0|Ps], [R0|Rs]) :-
    R0 is P0 + 1,
    lev_cells(Bs, Ca, P0, Ps, R0, Rs).

lev_cells([], _, _, [], _, []).
lev_cells([Cb|Bs], Ca, Diag, [Up|Ps], Left, [X|Xs]) :-
    ( Ca == Cb -> C = 0 ; C = 1 ),
    X is min(min(Up + 1, Left + 1), Diag + C),
    lev_cells(Bs, Ca, Up, Ps, X, Xs).

% ---------------------------------------------------------------------
% Cycles
% ---------------------------------------------------------------------

%  service_chain/2 stops at a repeat, so an is-a cycle does not hang
%  KBH: it silently cuts what a service inherits.
isa_cycles :-
    catalogue(M),
    (   current_predicate(M:is_a/2)
    ->  bounded_findall(A-B, M:is_a(A, B), Edges) -> true ; Edges = [] ),
    forall(graph_cycle(Edges, Cycle),
               (   Cycle = [X, Y|_],
                   clause_line(M:is_a(X, Y), File, Line),
                   atomic_list_concat(Cycle, ' -> ', Text),
                   note(File, Line, error, "is_a cycle: ~w (a service cannot be a kind of itself; service_chain/2 stops at the repeat, so the services of the cycle lose what they should inherit)", [Text])
               )).

%  Who is served before whom: the contract's rule that compares two
%  people (prioritized_user/3, rank_senior/3), asked for one person of
%  each category and class.  Ranks are numbers, so a cycle means someone
%  has two ranks: the rank clause that gives the second is named.
priority_cycles(Contract) :-
    (   before_rule(Contract, A, B, W, Before, Name),
        current_predicate(Name),
        representatives(Contract, People), People = [_, _|_]
    ->  findall(X-Y, ( member(X, People), member(Y, People), X \== Y,
                       bounded_findall(W, ( A = X, B = Y, Before ), Ws), memberchk(X, Ws) ),
                Edges),
        forall(graph_cycle(Edges, Cycle), priority_cycle(Contract, Name, Cycle))
    ;   true
    ).

priority_cycle(Contract, Name, Cycle) :-
    maplist(person_words(Contract), Cycle, Words),
    atomic_list_concat(Words, ' -> ', Text),
    (   member(P, Cycle), second_rank(Contract, P, R1, R2, File, Line)
    ->  person_words(Contract, P, PW),
        Name = _:PI,
        note(File, Line, error, "priority cycle: ~w, each served before the next by ~w: ~w has two ranks, ~w and ~w (the second from this clause)", [Text, PI, PW, R1, R2])
    ;   clause_line_of(Name, File, Line)
    ->  Name = _:PI,
        note(File, Line, error, "priority cycle: ~w, each served before the next by ~w", [Text, PI])
    ;   true
    ).

%  The rank clause that gives P a rank other than its first.
second_rank(Contract, P, R1, R2, File, Line) :-
    rank_rule(Contract, P, R, Goal),
    Goal = M:Head,
    bounded_findall(R-Ref, ( clause(M:Head, Body, Ref), call(M:Body) ), [R1-_|Rest]),
    member(R2-Ref2, Rest), R2 \== R1, !,
    clause_property(Ref2, file(File)), clause_property(Ref2, line_count(Line)).

before_rule(requests, A, B, W, user_priority_policy:prioritized_user(A, B, W), user_priority_policy:prioritized_user/3).
before_rule(objects, A, B, W, senior:rank_senior(A, B, W), senior:rank_senior/3).

rank_rule(requests, Id, R, user_priority_policy:user_rank(Id, R)).
rank_rule(objects, Id, R, senior:rank(Id, R)).

%  person(Contract, Id, Category, Class, File, Line): a fact of the
%  people KBH serves; Category is what the access rules name (user/5's
%  category; the office's designation).
person(requests, Id, Cat, Class, File, Line) :-
    current_predicate(user_facts:user/5),
    clause(user_facts:user(Id, _, Cat, Class, _), true, Ref),
    ref_line(Ref, File, Line).
person(objects, Id, D, D, File, Line) :-
    current_predicate(person_facts:person/6),
    clause(person_facts:person(Id, _, D, _, _, _), true, Ref),
    ref_line(Ref, File, Line).

representatives(Contract, People) :-
    findall(Cat-Class-Id, person(Contract, Id, Cat, Class, _, _), Rows),
    sort(1, @<, Rows, One),
    findall(Id, member(_-Id, One), People).

person_words(Contract, Id, Words) :-
    (   person(Contract, Id, Cat, _, _, _) -> format(atom(Words), "~w (~w)", [Id, Cat]) ; Words = Id ).

%  Cycles of a graph given as A-B edges, each once, as [A, B, ..., A],
%  each the shortest through its first node, that node the smallest.
graph_cycle(Edges, Cycle) :-
    vertices_edges_to_ugraph([], Edges, G),
    vertices(G, Vs),
    member(S, Vs),
    shortest_cycle(G, S, Cycle),
    \+ ( member(X, Cycle), X @< S ).

shortest_cycle(G, S, Cycle) :-
    bfs([[S]], G, S, [S], Cycle).

bfs([[X|P]|Q], G, S, Seen, Cycle) :-
    neighbours(X, G, Ns),
    (   memberchk(S, Ns)
    ->  reverse([S, X|P], Cycle)
    ;   exclude([N]>>memberchk(N, Seen), Ns, New),
        append(Seen, New, Seen1),
        findall([N, X|P], member(N, New), Longer),
        append(Q, Longer, Q1),
        bfs(Q1, G, S, Seen1, Cycle)
    ).

% ---------------------------------------------------------------------
% The catalogue and who may use it
% ---------------------------------------------------------------------

services_without_procedure :-
    catalogue(M),
    (   current_predicate(M:service_tasks/6), current_predicate(M:service/1)
    ->  forall(( clause(M:service(S), true, Ref),
                 bounded_outcome(M:service_tasks(S, by, for, from, to, _),
                                 error(error(existence_error(task_procedure, _), _))) ),
               (   ref_line(Ref, File, Line),
                   note(File, Line, error, "the Task-Procedure Base has no task procedure for ~w: neither it nor a service it is a kind of has a task_procedure/7 clause (add one, or an is_a/2 parent)", [S])
               ))
    ;   true
    ).

%  A requester without a rank is refused ("unranked user"); the office
%  cannot order urgent objects for a receiver without one.
unranked_categories(Contract) :-
    (   rank_rule(Contract, Id, _, Goal), Goal = M:_, current_module(M), Goal = M:G, functor(G, N, Ar),
        current_predicate(M:N/Ar)
    ->  findall(Cat, person(Contract, _, Cat, _, _, _), Cats0), sort(Cats0, Cats),
        forall(member(Cat, Cats), unranked(Contract, Cat, Id, Goal, M:N/Ar))
    ;   true
    ).

unranked(Contract, Cat, Id, Goal, PI) :-
    findall(Id-F-L, person(Contract, Id, Cat, _, F, L), All),
    include([I-_-_]>>bounded_findall(x, ( Id = I, Goal ), []), All, Unranked),
    (   Unranked == []
    ->  true
    ;   consequence(Contract, Why),
        (   length(All, N), length(Unranked, N)
        ->  Unranked = [_-File-Line|_],
            findall(I, member(I-_-_, Unranked), Ids), atomic_list_concat(Ids, ', ', IdText),
            category_words(Contract, Cat, CW),
            note(File, Line, warning, "~w has no rank: ~w gives none of its people (~w) a rank, so ~w", [CW, PI, IdText, Why])
        ;   forall(member(I-File-Line, Unranked),
                   note(File, Line, warning, "~w has no rank (~w gives none), so ~w", [I, PI, Why]))
        )
    ).

consequence(requests, "their requests are refused (unranked user)").
consequence(objects, "urgent objects for them cannot be ordered and are refused").

category_words(requests, Cat, W) :- format(atom(W), "user category ~w", [Cat]).
category_words(objects, Cat, W) :- format(atom(W), "designation '~w'", [Cat]).

%  The senior-nurse trap: a new category no access rule names, while the
%  rules name the others, gets none of what they give its neighbours.
unnamed_categories(Contract) :-
    access_modules(Contract, Ms0),
    include(current_module, Ms0, Ms),
    findall(Cat, person(Contract, _, Cat, _, _, _), Cats0), sort(Cats0, Cats),
    findall(naming(PI, File, Line, Named),
            ( member(M, Ms), rule_naming(M, Cats, PI, File, Line, Named) ), Namings),
    forall(( member(Cat, Cats), \+ ( member(naming(_, _, _, Ns), Namings), memberchk(Cat, Ns) ),
             Namings \== [] ),
           unnamed(Contract, Cat, Namings)).

access_modules(requests, [access_policy, service_execution_policy]).
access_modules(objects, [access_policy, delivery_execution_policy]).

%  PI (first clause at File:Line) names the categories Named.
rule_naming(M, Cats, N/A, File, Line, Named) :-
    current_predicate(M:N/A), functor(H, N, A),
    \+ predicate_property(M:H, imported_from(_)),
    findall(C, ( clause(M:H, B, _), sub_term(C, H-B), atom(C), memberchk(C, Cats) ), Named0),
    sort(Named0, Named), Named \== [],
    clause_line_of(M:N/A, File, Line).

%  Its neighbours: the named categories that share a word with it
%  (senior_nurse: nurse), else all the named ones.
unnamed(Contract, Cat, Namings) :-
    findall(C, ( member(naming(_, _, _, Ns), Namings), member(C, Ns) ), Named0), sort(Named0, Named),
    (   include(shares_a_word(Cat), Named, Near), Near \== [] -> true ; Near = Named ),
    findall(T, ( member(naming(PI, F, L, Ns), Namings), intersection(Ns, Near, [_|_]),
                 file_base_name(F, B), format(atom(T), "~w (~w:~w)", [PI, B, L]) ), Where),
    findall(I, person(Contract, I, Cat, _, _, _), Ids),
    once(person(Contract, _, Cat, _, File, Line)),
    atomic_list_concat(Ids, ', ', IdText),
    atomic_list_concat(Where, ', ', WhereText),
    atomic_list_concat(Near, ' or ', NearText),
    category_words(Contract, Cat, CW),
    note(File, Line, warning, "no rule of the access policies names ~w (~w), while ~w name ~w: its people get none of what these rules give a ~w",
         [CW, IdText, WhereText, NearText, NearText]).

shares_a_word(Cat, Other) :-
    split_string(Cat, "_ ", "", Ws1), split_string(Other, "_ ", "", Ws2),
    member(W, Ws1), W \== "", memberchk(W, Ws2), !.

unrequestable_services(requests) :-
    access_modules(requests, [_, M]),
    catalogue(C),
    (   current_predicate(M:may_request/2), current_predicate(C:service/1),
        person(requests, _, _, _, _, _)
    ->  forall(( clause(C:service(S), true, Ref),
                 bounded_findall(x, ( person(requests, U, _, _, _, _), M:may_request(U, S) ), []) ),
               (   ref_line(Ref, File, Line),
                   note(File, Line, warning, "nobody may request ~w: may_request/2 (service_execution_policy.P) allows it to no user of user_facts.P", [S])
               ))
    ;   true
    ).
unrequestable_services(objects).
unrequestable_services(none).

% ---------------------------------------------------------------------
% Termination: every exported predicate, under a time limit
% ---------------------------------------------------------------------

%  The exported predicates a caller may ask with every argument unbound,
%  as their mode comments say (`%! user_rank(?UID, ?Rank) is nondet.`,
%  no + argument; one without arguments needs none): asked with fresh
%  variables, all answers (at most 10000: a generator of endless
%  different answers is no loop), their output kept, their changes to
%  the facts undone (snapshot/1).  A predicate with a + argument is only
%  reached through these: asked with its input unbound, a rule written to
%  walk a given list would walk an endless one.  One still running at the
%  limit is named by the predicate that loops (looping_clause/5).
exported_goals_end(M, Ms, Seconds) :-
    (   module_property(M, exports(Exports)) -> true ; Exports = [] ),
    (   module_property(M, file(File)) -> mode_lines(File, Modes) ; Modes = [] ),
    forall(( member(N/A, Exports), functor(G, N, A), predicate_property(M:G, defined),
             askable_unbound(N, A, Modes) ),
           goal_ends(M:G, N/A, Ms, Seconds)).

askable_unbound(_, 0, _) :- !.
askable_unbound(N, A, Modes) :-
    member(mode(N, Args), Modes), length(Args, A),
    \+ memberchk(0'+, Args), !.

%  mode(Name, ArgModeChars) of each `%! Name(M1Arg, M2Arg...)` line.
mode_lines(File, Modes) :-
    read_file_to_string(File, Text, []),
    split_string(Text, "\n", "", Lines),
    findall(mode(N, Args), ( member(L, Lines), mode_line(L, N, Args) ), Modes).

mode_line(Line, N, Args) :-
    string_concat("%! ", Rest, Line),
    sub_string(Rest, B, 1, _, "("), !,
    sub_string(Rest, 0, B, _, NS), atom_string(N, NS),
    sub_string(Rest, B, _, 0, AfterName), sub_string(AfterName, 1, _, 0, ArgText0),
    (   sub_string(ArgText0, E, 1, _, ")") -> sub_string(ArgText0, 0, E, _, ArgText) ; ArgText = ArgText0 ),
    split_string(ArgText, ",", " ", Parts),
    maplist([P, C]>>( string_code(1, P, C) -> true ; C = 0'? ), Parts, Args).

goal_ends(Goal, PI, Ms, Seconds) :-
    catch(limited(Seconds, snapshot(with_output_to(string(_), findall(x, limit(10000, Goal), _)))),
          E, stopped(E, Goal, PI, Ms, Seconds)).

limited(Seconds, Goal) :-
    alarm(Seconds, kbh_check:stop_here, Id, [install(false)]),
    install_alarm(Id),
    call_cleanup(Goal, remove_alarm(Id)).

%  Runs in the interrupted goal's context (the alarm's signal).  Not
%  time_limit_exceeded: a policy's own catch-all must not mistake it.
:- public stop_here/0.
stop_here :-
    throw(kbh_check_stopped).

stopped(kbh_check_stopped, Goal, N/A, Ms, Seconds) :- !,
    (   looping_clause(Goal, Ms, _:FN/FA, File, Line)
    ->  (   found(_, _, error, Old), format(string(Key), "~w/~w did not finish", [FN, FA]),
            sub_string(Old, 0, _, _, Key)
        ->  true                            % asked through another goal before
        ;   asked(Goal, Asked),
            note(File, Line, error, "~w/~w did not finish within ~w s when asked ~w: a rule that never ends on these facts (one that calls itself with the same arguments, or follows a cycle in the facts)", [FN, FA, Seconds, Asked])
        )
    ;   Goal = M:_, module_property(M, file(File))
    ->  note(File, 1, error, "~w:~w/~w did not finish within ~w s", [M, N, A, Seconds])
    ;   true
    ).
stopped(error(resource_error(_), Ctx), M:G, N/A, Ms, _) :-
    is_dict(Ctx), get_dict(cycle, Ctx, Cycle), !,
    (   member(frame(_, FM:FG, _), Cycle), memberchk(FM, Ms), functor(FG, FN, FA),
        clause_line_of(FM:FN/FA, File, Line)
    ->  asked(M:G, Asked),
        note(File, Line, error, "~w/~w ran out of stack when asked ~w: a rule that calls itself without end", [FN, FA, Asked])
    ;   module_property(M, file(File)),
        note(File, 1, error, "~w:~w/~w ran out of stack: a rule that calls itself without end", [M, N, A])
    ).
stopped(_, _, _, _, _).     % an instantiation error and the like: the goal ends

%  The stack at the stop shows where the signal landed, which in a loop
%  of last calls (no frame kept per turn) or of backtracking into a rule
%  with endless answers may be any predicate the loop passes.  So the
%  goal runs again for a moment under the profiler, which counts the
%  calls and redos of every predicate and of every caller-callee edge.
%  The looping one is the policy rule (facts do not loop) busiest in its
%  own calls and redos plus the calls it makes (a rule that walks a cycle
%  of facts makes most of the calls to them: its own calls may be counted
%  once, as a last call replaces its frame), or one that calls itself and
%  is at least half as busy; its clause that calls itself, else its first
%  clause.
looping_clause(Goal, Ms, PI, File, Line) :-
    reset_profiler,
    setup_call_cleanup(profiler(_, cputime),
                       catch(limited(0.2, snapshot(with_output_to(string(_), findall(x, limit(10000, Goal), _)))),
                             kbh_check_stopped, true),
                       profiler(_, false)),
    profile_data(Data),
    get_dict(nodes, Data, Nodes),
    findall(Count-(M:N/A), ( member(Node, Nodes), get_dict(predicate, Node, M:N/A), memberchk(M, Ms),
                            functor(H, N, A), \+ predicate_property(M:H, number_of_rules(0)),
                            get_dict(call, Node, C), get_dict(redo, Node, R),
                            aggregate_all(sum(EC + ER), ( member(Callee, Nodes), get_dict(callers, Callee, Es),
                                                          member(node(M:N/A, _, _, _, EC, ER, _), Es) ), Made),
                            Count is C + R + Made ), Counted),
    max_member(Most-_, Counted),
    (   member(C1-PI, Counted), PI = M1:N1/A1, C1 * 2 >= Most, self_calling_clause(M1, N1, A1, File, Line)
    ->  true
    ;   member(Most-PI, Counted), PI = M1:N1/A1, clause_line_of(M1:N1/A1, File, Line)
    ),
    !.

%! kbh_loop_site(+Dir, :Goal, -Text) is semidet.
%  For a goal of the KB Planner that ran past its time limit at request
%  time: the rule of the Policy-Base of Dir that loops, found as the
%  termination check finds it (a moment under the profiler, its changes
%  undone), as "user_rank/2 (File:Line)".  Fails when it names none.
kbh_loop_site(Dir, Goal, Text) :-
    kbh_policy_files(Dir, Files),
    findall(M, ( member(F, Files), module_property(M, file(F)) ), Ms),
    looping_clause(Goal, Ms, _:N/A, File, Line),
    format(string(Text), "~w/~w (~w:~w)", [N, A, File, Line]).

self_calling_clause(M, N, A, File, Line) :-
    functor(H, N, A),
    clause(M:H, Body, Ref),
    sub_term(G, Body), callable(G), strip_module(G, _, G1), functor(G1, N, A), !,
    ref_line(Ref, File, Line).

asked(M:G, Asked) :-
    copy_term(G, C),
    numbervars(C, 0, _),
    format(atom(Asked), "~w:~W", [M, C, [numbervars(true), quoted(true)]]).

% ---------------------------------------------------------------------
% Helpers
% ---------------------------------------------------------------------

%  The Task-Procedure Base's module.  The policy modules are named in
%  facts, not in calls, so that kbh_loader's walk for undefined calls
%  (one per policy module; it once walked every module, this one too) finds no call of ours
%  to a module a folder lacks.
catalogue(task_procedure_base).

%  findall/3 with the time limit; fails when G does not finish or raises
%  an error: a looping rule met by the other checks is the termination
%  check's to name, not theirs to hang on or to judge by.  After one such
%  stop the other checks ask nothing more (each would wait the limit).
bounded_findall(T, G, L) :-
    bounded_outcome(findall(T, G, L0), true),
    L = L0.

%  Outcome: true, false or error(E) of once(G); fails at the time limit.
bounded_outcome(G, Outcome) :-
    \+ gave_up,
    time_limit(Seconds),
    catch(call_with_time_limit(Seconds, ( G -> O = true ; O = false )), E, true),
    (   var(E) -> Outcome = O
    ;   E == time_limit_exceeded -> assertz(gave_up), fail
    ;   Outcome = error(E)
    ).

ref_line(Ref, File, Line) :-
    clause_property(Ref, file(File)),
    clause_property(Ref, line_count(Line)).

clause_line(M:H, File, Line) :-
    clause(M:H, _, Ref), ref_line(Ref, File, Line), !.

clause_line_of(M:N/A, File, Line) :-
    functor(H, N, A),
    clause(M:H, _, Ref), ref_line(Ref, File, Line), !.
