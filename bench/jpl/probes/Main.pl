:- initialization(main, main).
main :- current_prolog_flag(argv, [Dir, File, NA|Rest]), atom_number(NA, N),
    use_module('/work/wt-jpl/src/main/prolog/kbh_loader'), use_module('/work/wt-jpl/src/main/prolog/kbh_java'),
    kbh_load_policy_dir(Dir, []), use_module('/tmp/jplw/probe'),
    ( Rest = [flags] -> dump_flags('/tmp/jplw/flags-swipl.txt')
    ; ( Rest = [Pre] -> term_to_atom(PreG, Pre), call(PreG) ; true ),
      probe_load(File),
      G = (plan_obj_delivery:delivery_list(_), plan_obj_delivery:delivery_location(_)),
      probe_time(G, N, M, C, I),
      format("swipl wall ~3f cpu ~3f inf ~w~n", [M, C, I]) ).
