package kbh.setting;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import kbh.planner.SettingContract;
import kbh.planner.SettingContract.Plan;
import kbh.planner.SettingContract.PlanEntry;
import kbh.planner.SettingContract.PlanVisit;
import kbh.planner.SettingContract.Req;

/**
 * The plan in force kept as requests come and go, so that a request taken in is planned alone and not with every
 * one outstanding: the Policy-Base gives each request's place in the plan once (setting_contract:plan_entries/2: its
 * key, visits and words), and a plan of any requests is their entries in the order of the keys. This class is the
 * mechanism; what comes first stays the Policy-Base's.
 *
 * <p>The Policy-Base stays the judge, too: the first plan after each change of knowledge, and every plan of a few
 * requests, is also made whole by plan/3 and compared. Where the two differ in a plan compared (an overlay that
 * orders requests by something the key does not say) the kept plan is given up for this run, the log says why,
 * and every plan is made whole from then on; a plan of more than {@link #ALWAYS_COMPARED} requests after the first
 * agreement is not compared again until the knowledge changes. A request without an entry (a requester the
 * knowledge no longer ranks, which plan/3 leaves out) has every plan made whole until the next change.
 */
final class KeptPlan {
    /** Up to this many requests, every plan is made both ways: cheap, and it checks the keys all the time. */
    static final int ALWAYS_COMPARED = 16;
    private static final org.slf4j.Logger LOG = org.slf4j.LoggerFactory.getLogger(KeptPlan.class);
    private static final Comparator<List<Long>> BY_KEY = (a, b) -> {
        for (int i = 0; i < Math.min(a.size(), b.size()); i++) {
            int c = Long.compare(a.get(i), b.get(i));
            if (c != 0) {
                return c;
            }
        }
        return Integer.compare(a.size(), b.size());
    };

    private final SettingContract contract;
    private final java.util.function.LongSupplier knowledge;
    private final Map<Long, PlanEntry> entries = new HashMap<>();
    /** The knowledge the entries were given under. */
    private long madeUnder = -1;
    /** Whether a plan made whole since that change agreed with the entries. */
    private boolean confirmed;
    /** Why the entries are not used any more, or null while they are. */
    private String givenUp;
    /**
     * Set when a request of the plan has no entry (no key: a request whose requester the knowledge no longer
     * ranks, which plan/3 leaves out): until the knowledge changes again, every plan is made whole.
     */
    private boolean wholeUntilChange;

    /**
     * @param knowledge the Policy-Base's count of changes of knowledge ({@code KBPlanner#knowledgeVersion})
     */
    KeptPlan(SettingContract contract, java.util.function.LongSupplier knowledge) {
        this.contract = contract;
        this.knowledge = knowledge;
    }

    /** @return the plan of the requests, those under way with the tasks done as given; plan/3's answer */
    synchronized Plan plan(List<Req> requests, Map<Long, Integer> done) {
        if (givenUp != null) {
            return contract.plan(requests, done);
        }
        long now = knowledge.getAsLong();
        if (now != madeUnder) { // what the entries said may have changed with the knowledge: ask again, and check
            entries.clear();
            madeUnder = now;
            confirmed = false;
            wholeUntilChange = false;
        }
        if (wholeUntilChange || !ask(requests)) {
            return contract.plan(requests, done);
        }
        Plan kept = fromEntries(requests, done);
        if (confirmed && requests.size() > ALWAYS_COMPARED) {
            return kept;
        }
        Plan whole = contract.plan(requests, done);
        if (whole.refusal() != null) {
            return whole; // the Policy-Base refused this plan: nothing to compare
        }
        if (!same(kept, whole)) {
            givenUp = "plan_entries/2 and plan/3 planned " + ids(requests) + " differently (" + kept.order() + " and "
                    + whole.order() + ")";
            LOG.warn("{}; every plan of this run is made whole by plan/3 (slower with many requests)", givenUp);
            entries.clear();
        } else if (requests.size() > 1) {
            confirmed = true;
        }
        return whole;
    }

    /** @return why the kept plan is not used (plan/3 plans every change), or null while it is */
    synchronized String givenUp() {
        return givenUp;
    }

    /** Asks the Policy-Base for the entries it has not given yet, in one question; false when it keeps none. */
    private boolean ask(List<Req> requests) {
        List<Req> missing = requests.stream().filter(r -> !entries.containsKey(r.id())).toList();
        if (missing.isEmpty()) {
            return true;
        }
        List<PlanEntry> given;
        try {
            given = contract.planEntries(missing);
        } catch (kbh.planner.PolicyException e) {
            // plan/3 says what becomes of such a request (the hospital's leaves it out): it plans them all.
            LOG.info("the kept plan has no entry for every request ({}); plans are made whole until the knowledge"
                    + " changes", e.getMessage());
            wholeUntilChange = true;
            return false;
        }
        if (given == null) {
            givenUp = "the Policy-Base's plan has no key (plan_entries/2 answers none)";
            return false;
        }
        if (entries.size() > 2 * requests.size() + 100) {
            entries.keySet().retainAll(requests.stream().map(Req::id).toList()); // the done and withdrawn ones go
        }
        given.forEach(e -> entries.put(e.id(), e));
        for (Req r : missing) {
            if (!entries.containsKey(r.id())) {
                LOG.info("setting_contract:plan_entries/2 gave no entry for request {}; plans are made whole until"
                        + " the knowledge changes", r.id());
                wholeUntilChange = true;
                return false;
            }
        }
        return true;
    }

    /** The entries of the requests by key; of a request under way its visits from the first task not done. */
    private Plan fromEntries(List<Req> requests, Map<Long, Integer> done) {
        if (requests.isEmpty()) {
            return new Plan(List.of(), List.of(), "nothing to do", null);
        }
        List<PlanEntry> sorted = new ArrayList<>(requests.size());
        requests.forEach(r -> sorted.add(entries.get(r.id())));
        sorted.sort(Comparator.comparing(PlanEntry::key, BY_KEY));
        List<Long> order = new ArrayList<>(sorted.size());
        List<PlanVisit> visits = new ArrayList<>(2 * sorted.size());
        StringBuilder summary = new StringBuilder();
        for (PlanEntry e : sorted) {
            order.add(e.id());
            List<PlanVisit> mine = e.visits();
            visits.addAll(mine.subList(Math.min(done.getOrDefault(e.id(), 0), mine.size()), mine.size()));
            summary.append(summary.length() == 0 ? "" : ", ").append(e.part());
        }
        return new Plan(order, visits, summary.toString(), null);
    }

    private static boolean same(Plan a, Plan b) {
        if (!a.order().equals(b.order()) || !a.summary().equals(b.summary())
                || a.visits().size() != b.visits().size()) {
            return false;
        }
        for (int i = 0; i < a.visits().size(); i++) {
            PlanVisit x = a.visits().get(i);
            PlanVisit y = b.visits().get(i);
            if (x.placeId() != y.placeId() || x.tasks().size() != y.tasks().size()) {
                return false;
            }
            for (int t = 0; t < x.tasks().size(); t++) {
                if (!java.util.Arrays.equals(x.tasks().get(t), y.tasks().get(t))) {
                    return false;
                }
            }
        }
        return true;
    }

    private static String ids(List<Req> requests) {
        List<Long> ids = requests.stream().map(Req::id).toList();
        return ids.size() <= 10 ? "requests " + ids : ids.size() + " requests";
    }
}
