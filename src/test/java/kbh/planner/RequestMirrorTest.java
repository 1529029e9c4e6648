package kbh.planner;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Random;
import kbh.planner.SettingContract.Req;
import kbh.util.KbhHome;
import org.jpl7.Term;
import org.junit.jupiter.api.Test;

/**
 * The request list kept on Prolog's side between questions is the list each question is about: whatever came,
 * went, was reordered or given an id twice, and after a question that had no answer (issue 28).
 */
class RequestMirrorTest {
    private static final String IDS_AND_PLACES =
            "findall(I-F, member(request(I, _, _, _, F, _, _), _Rs), Seen), length(_Rs, N)";

    @Test
    void everyQuestionSeesTheListItIsAbout() {
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("hospital"), KBPlanner.DEFAULT_TIME_LIMIT);
        RequestMirror mirror = new RequestMirror(kb);
        RequestMirror other = new RequestMirror(kb); // another robot's contract keeps its own list
        Random r = new Random(5);
        List<Req> list = new ArrayList<>();
        long next = 1;
        for (int step = 0; step < 300; step++) {
            switch (r.nextInt(6)) {
                case 0, 1, 2 -> list.add(req(next++, r));
                case 3 -> {
                    if (!list.isEmpty()) {
                        list.remove(r.nextInt(list.size()));
                    }
                }
                case 4 -> {
                    if (!list.isEmpty()) { // the same id with another place: sent again, not kept
                        int i = r.nextInt(list.size());
                        list.set(i, new Req(list.get(i).id(), "provideInfo", "d01", "p03", "place" + r.nextInt(9),
                                "maleWard", null));
                    }
                }
                default -> {
                    if (list.size() > 1) {
                        java.util.Collections.swap(list, 0, list.size() - 1);
                    }
                }
            }
            if (step % 50 == 7 && !list.isEmpty()) {
                list.add(list.get(0)); // an id twice: sent whole
            }
            assertSeen(list, mirror.once(IDS_AND_PLACES, list), "step " + step);
            if (step % 3 == 0) {
                List<Req> few = list.subList(0, Math.min(3, list.size()));
                assertSeen(few, other.once(IDS_AND_PLACES, few), "the other contract, step " + step);
            }
            if (step % 40 == 0) {
                assertNull(mirror.once("member(_, _Rs), fail", list), "no answer");
            }
        }
    }

    @Test
    void oneMoreRequestSendsOneAndOneFewerSendsNone() {
        KBPlanner kb = new KBPlanner(KbhHome.policyBase("hospital"), KBPlanner.DEFAULT_TIME_LIMIT);
        RequestMirror mirror = new RequestMirror(kb);
        Random r = new Random(1);
        List<Req> list = new ArrayList<>();
        for (long id = 1; id <= 1000; id++) {
            list.add(req(id, r));
        }
        mirror.once(IDS_AND_PLACES, list);
        assertEquals(1000, mirror.sent());
        list.add(req(1001, r));
        assertSeen(list, mirror.once(IDS_AND_PLACES, list), "one more");
        assertEquals(1001, mirror.sent());
        list.remove(500);
        assertSeen(list, mirror.once(IDS_AND_PLACES, list), "one fewer");
        assertEquals(1001, mirror.sent());
        mirror.once("fail", list); // no answer: what Prolog keeps is not known, so the next is sent whole
        assertSeen(list, mirror.once(IDS_AND_PLACES, list), "after no answer");
        assertEquals(2001, mirror.sent());
    }

    private static Req req(long id, Random r) {
        return new Req(id, "guidePatient", "n01", "p0" + (1 + r.nextInt(5)), "place" + r.nextInt(9), "maleWard", null);
    }

    private static void assertSeen(List<Req> list, Map<String, Term> answer, String when) {
        assertEquals(list.size(), answer.get("N").intValue(), when);
        List<String> expected = list.stream().map(q -> q.id() + "-" + q.from()).toList();
        List<String> seen = Terms.list(answer.get("Seen")).stream().map(t -> t.arg(1).longValue() + "-"
                + t.arg(2).name()).toList();
        assertEquals(expected, seen, when);
    }
}
