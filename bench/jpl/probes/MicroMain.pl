:- initialization(main, main).
main :- current_prolog_flag(argv, [Dir, File, NA]), atom_number(NA, N),
    use_module('/work/wt-jpl/src/main/prolog/kbh_loader'), use_module('/work/wt-jpl/src/main/prolog/kbh_java'),
    kbh_load_policy_dir(Dir, []), use_module('/tmp/jplw/probe'), use_module('/tmp/jplw/micro'),
    probe_load(File), forall(between(1,3,_), (m(N, A, B, C, D, E), format("swipl: true ~2f cwtl(true) ~2f confid ~2f cwtl(confid) ~2f all ~2f us~n", [A,B,C,D,E]))).
