package kbh.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import kbh.bench.ApiBenchmark.Latency;
import kbh.bench.ApiBenchmark.Result;
import kbh.bench.ApiBenchmark.Settings;
import kbh.bench.ApiBenchmark.Throughput;

/** What {@code kbh bench api} reports: a table for people, and api.csv (metric,value,unit) for scripts. */
public final class ApiReport {
    private ApiReport() {
    }

    /** @return the table printed at the end */
    public static String table(Settings s, Result r) {
        Throughput t = r.throughput();
        Latency l = r.latency();
        StringBuilder b = new StringBuilder();
        b.append(String.format(Locale.ROOT, "%-58s %12s %s%n", "kbh serve API (hospital, --speed 1)", "value", "unit"));
        row(b, "throughput: clients", t.clients(), "");
        row(b, "throughput: warm-up requests (outstanding at start)", t.planBefore(), "requests");
        row(b, "throughput: requests posted", t.attempted(), "requests");
        row(b, "throughput: accepted (201)", t.accepted(), "requests");
        row(b, "throughput: outstanding at the end (all planned each time)", t.planAfter(), "requests");
        row(b, "throughput: distinct ids given / in GET /api/plan", t.distinctIds(), "requests");
        // two values on one row, so that a mismatch shows at a glance: cut the unit and append the second
        b.setLength(b.length() - System.lineSeparator().length() - " requests".length());
        b.append(String.format(Locale.ROOT, " / %d requests%n", t.planned()));
        row(b, "throughput: wall time", t.wallSeconds(), "s");
        row(b, "throughput: accepted per second, whole run", t.acceptedPerSecond(), "1/s");
        row(b, "throughput: accepted per second, first 10%", t.firstTenthPerSecond(), "1/s");
        row(b, "throughput: accepted per second, last 10%", t.lastTenthPerSecond(), "1/s");
        row(b, "throughput: per-request latency p50", t.p50Ms(), "ms");
        row(b, "throughput: per-request latency p95", t.p95Ms(), "ms");
        row(b, "throughput: per-request latency max", t.maxMs(), "ms");
        row(b, "throughput: latency p50, first 10% posted", t.firstTenthP50Ms(), "ms");
        row(b, "throughput: latency p50, last 10% posted", t.lastTenthP50Ms(), "ms");
        row(b, "latency: samples timed (after " + s.latencyWarmup() + " untimed)", l.timed(), "requests");
        row(b, "latency: POST to plan event, median", l.medianMs(), "ms");
        row(b, "latency: POST to plan event, p95", l.p95Ms(), "ms");
        row(b, "latency: POST to plan event, min", l.minMs(), "ms");
        row(b, "latency: POST to plan event, max", l.maxMs(), "ms");
        row(b, "latency: POST to its 201, median", l.postMedianMs(), "ms");
        for (ApiQueue.Point p : r.queue().points()) {
            row(b, String.format(Locale.ROOT, "queue: POST to 201 at %,d outstanding, p50", p.outstanding()), p.p50Ms(),
                    "ms");
            row(b, String.format(Locale.ROOT, "queue: POST to 201 at %,d outstanding, p95", p.outstanding()), p.p95Ms(),
                    "ms");
        }
        b.append(String.format(Locale.ROOT, "(each GET read %d times with the queue full, after %d untimed)%n",
                ApiQueue.LIST_READS, ApiQueue.UNTIMED_READS));
        for (ApiQueue.Read read : r.queue().reads()) {
            row(b, String.format(Locale.ROOT, "queue: GET %s with %,d outstanding, median", read.path(),
                    r.queue().listed()), read.medianMs(), "ms");
            row(b, String.format(Locale.ROOT, "queue: GET %s with %,d outstanding, p95", read.path(),
                    r.queue().listed()), read.p95Ms(), "ms");
        }
        row(b, "total wall time (three servers, start to stop)", r.wallSeconds(), "s");
        StringBuilder d = new StringBuilder("accepted per second by tenth of the run:");
        for (double x : t.deciles()) {
            d.append(String.format(Locale.ROOT, " %.1f", x));
        }
        b.append(d).append(System.lineSeparator());
        if (!t.statuses().isEmpty()) {
            b.append("throughput answers by status: ").append(t.statuses()).append(System.lineSeparator());
        }
        for (String e : t.errors()) {
            b.append("  throughput, not 201: ").append(e).append(System.lineSeparator());
        }
        for (String e : l.errors()) {
            b.append("  latency: ").append(e).append(System.lineSeparator());
        }
        return b.toString();
    }

    /** Whole numbers without decimals (counts), others with one. */
    private static void row(StringBuilder b, String what, double v, String unit) {
        b.append(String.format(Locale.ROOT, v == Math.rint(v) && Math.abs(v) < 1e9 ? "%-58s %12.0f %s%n"
                : "%-58s %12.1f %s%n", what, v, unit));
    }

    /** Writes api.csv (metric,value,unit) into out. @return the file */
    public static Path writeCsv(Path out, Settings s, Result r) throws IOException {
        Throughput t = r.throughput();
        Latency l = r.latency();
        List<List<String>> lines = new ArrayList<>();
        csv(lines, "clients", t.clients(), "count");
        csv(lines, "requests_per_client", s.requestsPerClient(), "count");
        csv(lines, "warmup_requests", t.warmupPosted(), "count");
        csv(lines, "outstanding_at_start", t.planBefore(), "count");
        csv(lines, "requests_posted", t.attempted(), "count");
        csv(lines, "requests_accepted", t.accepted(), "count");
        csv(lines, "requests_not_accepted", t.attempted() - t.accepted(), "count");
        csv(lines, "outstanding_at_end", t.planAfter(), "count");
        csv(lines, "distinct_ids", t.distinctIds(), "count");
        csv(lines, "planned_at_end", t.planned(), "count");
        csv(lines, "throughput_wall", t.wallSeconds(), "s");
        csv(lines, "accepted_per_second", t.acceptedPerSecond(), "1/s");
        csv(lines, "accepted_per_second_first_10pct", t.firstTenthPerSecond(), "1/s");
        csv(lines, "accepted_per_second_last_10pct", t.lastTenthPerSecond(), "1/s");
        for (int d = 0; d < t.deciles().length; d++) {
            csv(lines, "accepted_per_second_tenth_" + (d + 1), t.deciles()[d], "1/s");
        }
        csv(lines, "request_latency_p50", t.p50Ms(), "ms");
        csv(lines, "request_latency_p95", t.p95Ms(), "ms");
        csv(lines, "request_latency_max", t.maxMs(), "ms");
        csv(lines, "request_latency_p50_first_10pct", t.firstTenthP50Ms(), "ms");
        csv(lines, "request_latency_p50_last_10pct", t.lastTenthP50Ms(), "ms");
        csv(lines, "plan_event_samples", l.timed(), "count");
        csv(lines, "plan_event_missed", l.missed(), "count");
        csv(lines, "plan_event_latency_median", l.medianMs(), "ms");
        csv(lines, "plan_event_latency_p95", l.p95Ms(), "ms");
        csv(lines, "plan_event_latency_min", l.minMs(), "ms");
        csv(lines, "plan_event_latency_max", l.maxMs(), "ms");
        csv(lines, "post_response_median", l.postMedianMs(), "ms");
        for (ApiQueue.Point p : r.queue().points()) {
            csv(lines, "queue_post_p50_at_" + p.outstanding(), p.p50Ms(), "ms");
            csv(lines, "queue_post_p95_at_" + p.outstanding(), p.p95Ms(), "ms");
        }
        csv(lines, "queue_list_requests", r.queue().listed(), "count");
        for (ApiQueue.Read read : r.queue().reads()) {
            String key = read.path().equals("/api/requests") ? "list" : read.path().substring("/api/".length());
            csv(lines, "queue_" + key + "_median", read.medianMs(), "ms");
            csv(lines, "queue_" + key + "_p95", read.p95Ms(), "ms");
        }
        csv(lines, "total_wall", r.wallSeconds(), "s");
        Files.createDirectories(out);
        Path f = out.resolve("api.csv");
        CsvFile.write(f, List.of("metric", "value", "unit"), lines);
        return f;
    }

    /** Whole numbers as integers, others with three decimals. */
    private static void csv(List<List<String>> lines, String metric, double v, String unit) {
        lines.add(List.of(metric, v == Math.rint(v) && Math.abs(v) < 1e15 ? String.valueOf((long) v)
                : String.format(Locale.ROOT, "%.3f", v), unit));
    }
}
