package kbh.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import kbh.planner.hospital.ServiceRequest;
import kbh.planner.office.DeliveryObject;

/**
 * What {@code kbh diff} prints: how many plans differ, the first few differences with the set, both plans and both
 * folders' explanations one above the other, and a count per policy question. Only what the folders answered and
 * the seed go in, never a time, so the same seed prints the same report.
 */
final class DiffReport {
    private final boolean objects;
    private final int shown;
    private final List<String> details = new ArrayList<>();
    private final Map<PlanDifference, Integer> perQuestion = new EnumMap<>(PlanDifference.class);
    private int differing;

    /**
     * @param objects true for a setting of objects (the office's contract), false for one of requests
     * @param show how many differences to print in full (--show)
     */
    DiffReport(boolean objects, int show) {
        this.objects = objects;
        this.shown = show;
        for (PlanDifference d : PlanDifference.values()) {
            perQuestion.put(d, 0);
        }
    }

    /**
     * Records one case's answers: a case whose plans differ is counted per plan question, and printed in full while
     * --show allows; a case planned alike, per word question.
     */
    void add(DiffMessages.Case c, DiffMessages.Answer a, DiffMessages.Answer b) {
        Set<PlanDifference> diff = PlanDifference.between(a, b);
        if (diff.stream().noneMatch(PlanDifference::changesThePlan)) {
            // planned alike: only its words may differ, counted apart
            diff.forEach(d -> perQuestion.merge(d, 1, Integer::sum));
            return;
        }
        differing++;
        diff.stream().filter(PlanDifference::changesThePlan).forEach(d -> perQuestion.merge(d, 1, Integer::sum));
        if (differing <= shown) {
            details.add(detail(c, a, b, diff));
        }
    }

    /** @return how many cases were planned differently */
    int differing() {
        return differing;
    }

    /** Prints the report. */
    void print(PrintWriter out, int cases, long seed, Path a, Path b) {
        out.printf("kbh diff: %d sets of %s from seed %d, each planned under%n  A  %s%n  B  %s%n", cases,
                objects ? "objects" : "requests", seed, a, b);
        out.printf("%d of %d plans differ.%n", differing, cases);
        for (int i = 0; i < details.size(); i++) {
            out.printf("%nDifference %d of %d: %s", i + 1, differing, details.get(i));
        }
        if (differing > details.size() && shown > 0) {
            out.printf("%n(the first %d of %d differences shown; --show K shows more)%n", details.size(), differing);
        }
        if (differing > 0) {
            out.printf("%nBy policy question (a set may differ in more than one):%n");
            questions(out, true);
        }
        if (perQuestion.entrySet().stream().anyMatch(e -> !e.getKey().changesThePlan() && e.getValue() > 0)) {
            out.printf("%nSets planned alike, worded differently (not counted as differences):%n");
            questions(out, false);
        }
        out.flush();
    }

    private void questions(PrintWriter out, boolean plan) {
        for (PlanDifference d : PlanDifference.values()) {
            if (d.changesThePlan() == plan) {
                out.printf("  %-9s %6d  %s%n", d.word(), perQuestion.get(d), d.meaning(objects));
            }
        }
    }

    private String detail(DiffMessages.Case c, DiffMessages.Answer a, DiffMessages.Answer b,
            Set<PlanDifference> diff) {
        StringBuilder s = new StringBuilder();
        s.append("set ").append(c.number()).append(", in ")
                .append(String.join(", ", diff.stream().map(PlanDifference::word).toList())).append('\n');
        if (objects) {
            s.append("  objects\n");
            for (DeliveryObject o : c.objects()) {
                line(s, "    " + o.id() + "  " + o.category() + " for " + o.receiver()
                        + (o.confidential() ? ", confidential" : o.urgent() ? ", urgent" : ""));
            }
            if (c.objects().isEmpty()) {
                s.append("    (none)\n");
            }
        } else {
            s.append("  requests\n");
            for (ServiceRequest r : c.requests()) {
                line(s, "    " + r.id() + "  " + r.service() + " by " + r.requestedBy() + " for " + r.requestedFor()
                        + ", " + r.from() + " -> " + r.to());
            }
        }
        line(s, "  plan A  " + plan(a));
        line(s, "  plan B  " + plan(b));
        if (!objects && diff.contains(PlanDifference.VISITS)) {
            line(s, "  legs A  " + String.join(", ", a.visits()));
            line(s, "  legs B  " + String.join(", ", b.visits()));
        }
        why(s, "A", a);
        why(s, "B", b);
        return s.toString();
    }

    /** @return "serves 2, 1; refused 3" (requests) or "serves kim, ali; visits Room 8408 (kim), ..." (objects) */
    private String plan(DiffMessages.Answer p) {
        if (objects && !p.refused().isEmpty()) {
            return "refused: " + String.join(" ", p.refused().values());
        }
        String serves = p.order().isEmpty() ? "serves none" : "serves " + String.join(", ", p.order());
        if (objects) {
            return serves + "; visits " + String.join(", ", p.visits());
        }
        return p.refused().isEmpty() ? serves : serves + "; refused " + String.join(", ", p.refused().keySet());
    }

    /** Appends one line; names and sentences come from the folders' files, so control characters are shown. */
    private static void line(StringBuilder s, String text) {
        s.append(kbh.util.Printable.inLine(text)).append('\n');
    }

    private static void why(StringBuilder s, String label, DiffMessages.Answer p) {
        String head = "  why " + label + "   ";
        if (p.why().isEmpty()) {
            s.append(head).append("(no explanation)\n");
        }
        for (String line : p.why()) {
            line(s, head + line);
            head = " ".repeat(head.length());
        }
    }
}
