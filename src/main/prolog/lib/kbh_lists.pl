/*  kbh_lists.pl -- list helpers the thesis imported from XSB's library
    `lists' but that SWI-Prolog's XSB emulation does not provide.

    Part of the shared library (src/main/prolog/lib/): mechanism that
    policy modules import ("import remove_duplicates/2 from kbh_lists."),
    resolved here by the loader after the folder's overlay chain.  Not a
    thesis listing; see PORTING.md.
*/
:- module(kbh_lists, [remove_duplicates/2]).
:- use_module(library(lists)).

%! remove_duplicates(+List, -Set) is det.
%  Set is List without repeated elements (compared with ==), in the
%  order of their FIRST occurrence: remove_duplicates([a,b,a,c],[a,b,c]).
%  SWI-Prolog's list_to_set/2 keeps exactly that order and sorts once
%  instead of scanning the elements seen so far: n log n, not n squared
%  (delivery_list/1 de-duplicates every receiver of a request).
remove_duplicates(List, Set) :-
    list_to_set(List, Set).
