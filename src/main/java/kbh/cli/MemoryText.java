package kbh.cli;

import com.fasterxml.jackson.databind.PropertyNamingStrategies;
import com.fasterxml.jackson.databind.annotation.JsonNaming;
import java.io.IOException;
import java.io.StringWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import kbh.memory.Experience;
import kbh.memory.LongTermMemory;
import kbh.memory.Recall;
import kbh.util.Printable;
import kbh.util.Timeline;
import org.apache.commons.csv.CSVFormat;
import org.apache.commons.csv.CSVPrinter;

/** How {@code kbh memory} says what is remembered: a table, JSON (Jackson) or CSV (Apache Commons CSV). */
final class MemoryText {
    private static final CSVFormat CSV = CSVFormat.DEFAULT.builder().setRecordSeparator('\n').get();

    private MemoryText() {
    }

    static String table(LongTermMemory ltm) {
        StringBuilder b = new StringBuilder();
        List<LongTermMemory.Stored> all = ltm.experiences();
        b.append("Memory ").append(ltm.where()).append(": ").append(all.size()).append(" experience(s)\n");
        if (!all.isEmpty()) {
            b.append(String.format(Locale.ROOT, "%-6s %-10s %5s %7s  %-16s %-8s %-8s %-11s %4s  %s%n", "id", "stored",
                    "shift", "request", "service", "by", "for", "outcome", "legs", "hand-overs"));
        }
        for (LongTermMemory.Stored s : all) {
            Experience e = s.experience();
            List<String> hand = new ArrayList<>();
            for (Experience.HandOver h : e.handOvers()) {
                hand.add(h.receiver() + (h.present() ? " present" : " absent") + " " + Timeline.clock(h.simMs()));
            }
            b.append(Printable.of(String.format(Locale.ROOT, "%-6d %-10s %5d %7d  %-16s %-8s %-8s %-11s %4d  %s",
                    s.id(), s.storedOn(), e.shift(), e.requestId(), e.service(), e.requestedBy(), e.requestedFor(),
                    e.outcome(), e.legs().size(), hand.isEmpty() ? "-" : String.join(", ", hand)))).append('\n');
        }
        List<Recall.LegDuration> legs = ltm.legDurations();
        if (!legs.isEmpty()) {
            b.append("\nLearned leg durations (mean of the legs driven to the end)\n");
            for (Recall.LegDuration l : legs) {
                b.append(Printable.of(String.format(Locale.ROOT, "  %s -> %s: %.1f s (%d leg%s)%n", l.from(), l.to(),
                        l.meanSeconds(), l.count(), l.count() == 1 ? "" : "s")));
            }
        }
        List<Recall.AbsenceRate> absences = ltm.absenceRates();
        if (!absences.isEmpty()) {
            b.append("\nHand-overs by receiver and hour of the simulated day\n");
            for (Recall.AbsenceRate a : absences) {
                b.append(Printable.of(String.format(Locale.ROOT, "  %s at %02d h: absent %.0f %% of %d attempt(s)%n",
                        a.person(), a.hourOfDay(), a.rate() * 100, a.count())));
            }
        }
        return b.toString();
    }

    /** One experience as JSON. */
    @JsonNaming(PropertyNamingStrategies.SnakeCaseStrategy.class)
    record ExperienceJson(long id, String storedOn, int shift, long requestId, String service, String requestedBy,
            String requestedFor, String outcome, String reason, double simStart, double simEnd, List<LegJson> legs,
            List<HandOverJson> handOvers, List<NoteJson> brakes, List<NoteJson> cancellations,
            List<NoteJson> replans) {
    }

    /** A brake (its reason), a cancellation (who) or a re-plan (why) as JSON, at simulated second t. */
    record NoteJson(double t, String text) {
        static List<NoteJson> of(List<Experience.Note> notes) {
            return notes.stream().map(n -> new NoteJson(n.simMs() / 1000.0, n.text())).toList();
        }
    }

    /** A leg as JSON: times in simulated seconds, no planned length when no path was found. */
    @JsonNaming(PropertyNamingStrategies.SnakeCaseStrategy.class)
    record LegJson(String from, String to, Double plannedM, double drivenM, double start, double end, String outcome) {
    }

    /** A hand-over attempt as JSON. */
    @JsonNaming(PropertyNamingStrategies.SnakeCaseStrategy.class)
    record HandOverJson(String receiver, boolean present, double t, int hourOfDay) {
    }

    /** What {@code show --json} prints. */
    @JsonNaming(PropertyNamingStrategies.SnakeCaseStrategy.class)
    record MemoryJson(String memory, List<ExperienceJson> experiences, List<Recall.LegDuration> legDurations,
            List<Recall.AbsenceRate> absenceRates) {
    }

    static String json(LongTermMemory ltm) {
        List<ExperienceJson> out = new ArrayList<>();
        for (LongTermMemory.Stored s : ltm.experiences()) {
            Experience e = s.experience();
            out.add(new ExperienceJson(s.id(), s.storedOn(), e.shift(), e.requestId(), e.service(), e.requestedBy(),
                    e.requestedFor(), e.outcome(), e.reason(), e.simStartMs() / 1000.0, e.simEndMs() / 1000.0,
                    e.legs().stream().map(l -> new LegJson(l.from(), l.to(),
                            Double.isNaN(l.plannedMetres()) ? null : l.plannedMetres(), l.drivenMetres(),
                            l.simStartMs() / 1000.0, l.simEndMs() / 1000.0, l.outcome())).toList(),
                    e.handOvers().stream().map(h -> new HandOverJson(h.receiver(), h.present(), h.simMs() / 1000.0,
                            h.hourOfDay())).toList(),
                    NoteJson.of(e.brakes()), NoteJson.of(e.cancellations()), NoteJson.of(e.replans())));
        }
        return kbh.util.JsonOutput.line(new MemoryJson(ltm.where(), out, ltm.legDurations(), ltm.absenceRates()))
                + "\n";
    }

    /** CSV text and how many data lines it has. */
    record Csv(String text, int rows) {
    }

    static Csv csv(LongTermMemory ltm, String what) throws IOException {
        List<String> header;
        List<List<Object>> rows = new ArrayList<>();
        List<LongTermMemory.Stored> all = ltm.experiences();
        switch (what) {
            case "experiences" -> {
                header = List.of("id", "stored_on", "shift", "request_id", "service", "requested_by", "requested_for",
                        "outcome", "reason", "sim_start_s", "sim_end_s", "legs", "hand_overs", "brakes",
                        "cancellations", "replans");
                for (LongTermMemory.Stored s : all) {
                    Experience e = s.experience();
                    rows.add(List.of(s.id(), s.storedOn(), e.shift(), e.requestId(), e.service(), e.requestedBy(),
                            e.requestedFor(), e.outcome(), e.reason() == null ? "" : e.reason(), seconds(e.simStartMs()),
                            seconds(e.simEndMs()), e.legs().size(), e.handOvers().size(), e.brakes().size(),
                            e.cancellations().size(), e.replans().size()));
                }
            }
            case "legs" -> {
                header = List.of("experience_id", "shift", "request_id", "service", "leg", "from", "to", "planned_m",
                        "driven_m", "sim_start_s", "sim_end_s", "outcome");
                for (LongTermMemory.Stored s : all) {
                    Experience e = s.experience();
                    int n = 0;
                    for (Experience.Leg l : e.legs()) {
                        rows.add(List.of(s.id(), e.shift(), e.requestId(), e.service(), ++n,
                                l.from() == null ? "" : l.from(), l.to(), Double.isNaN(l.plannedMetres()) ? ""
                                : String.format(Locale.ROOT, "%.2f", l.plannedMetres()),
                                String.format(Locale.ROOT, "%.2f", l.drivenMetres()), seconds(l.simStartMs()),
                                seconds(l.simEndMs()), l.outcome()));
                    }
                }
            }
            case "hand-overs" -> {
                header = List.of("experience_id", "shift", "request_id", "receiver", "present", "sim_s", "hour_of_day");
                for (LongTermMemory.Stored s : all) {
                    Experience e = s.experience();
                    for (Experience.HandOver h : e.handOvers()) {
                        rows.add(List.of(s.id(), e.shift(), e.requestId(), h.receiver(), h.present() ? 1 : 0,
                                seconds(h.simMs()), h.hourOfDay()));
                    }
                }
            }
            default -> throw new IllegalArgumentException("--what must be legs, experiences or hand-overs, not '"
                    + Printable.of(what) + "'");
        }
        StringWriter w = new StringWriter();
        try (CSVPrinter p = new CSVPrinter(w, CSV)) {
            p.printRecord(header);
            for (List<Object> r : rows) {
                p.printRecord(r);
            }
        }
        return new Csv(w.toString(), rows.size());
    }

    private static String seconds(long ms) {
        return String.format(Locale.ROOT, "%.3f", ms / 1000.0);
    }
}
