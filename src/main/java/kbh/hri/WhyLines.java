package kbh.hri;

import java.util.List;

/** Picks the lines of the Policy-Base's explanation that are about one request. */
final class WhyLines {
    private WhyLines() {
    }

    /** @return the lines that begin with "request N " or name it as "request N" elsewhere */
    static List<String> about(long id, List<String> lines) {
        return kbh.planner.ExplanationStep.about(id, lines.stream().map(kbh.planner.ExplanationStep::line).toList());
    }
}
