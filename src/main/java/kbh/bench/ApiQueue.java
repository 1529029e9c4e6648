package kbh.bench;

import java.io.IOException;
import java.net.http.HttpResponse;
import java.util.ArrayList;
import java.util.List;

/**
 * The queue run of {@code kbh bench api}: one client posts requests one at a time into a fresh server until the
 * queue holds as many as asked, and each POST is timed to its 201 by how many requests were outstanding when it was
 * posted; then what a panel reads ({@code GET /api/requests}, {@code /api/plan}, {@code /api/why}) is timed with the
 * queue full. What a user
 * waits for as the queue grows, not how fast many clients fill it (the throughput run).
 */
final class ApiQueue {
    /** Requests timed at each queue size: those posted while 10 to 29 (100 to 119, ...) were outstanding. */
    static final int SAMPLES = 20;
    /** Times each read (GET /api/requests, /api/plan, /api/why) is timed with the queue full. */
    static final int LIST_READS = 20;
    /**
     * Reads of each kind asked first and not timed: the server's first answer of a kind compiles its code (a panel
     * that polls every few seconds reads warm), and with 20 samples one cold read would be the p95.
     */
    static final int UNTIMED_READS = 2;

    /** POSTs to their 201 posted while this many requests were outstanding (or up to SAMPLES more). */
    record Point(int outstanding, int samples, double p50Ms, double p95Ms) {
    }

    /** One of a panel's reads, timed with the queue full. */
    record Read(String path, double medianMs, double p95Ms) {
    }

    /** The reads timed with the queue full, in this order. */
    static final List<String> READS = List.of("/api/requests", "/api/plan", "/api/why");

    /**
     * @param points POST-to-201 at each queue size asked
     * @param reads each of {@link #READS} with the queue full
     * @param listed requests the list held
     */
    record Result(List<Point> points, List<Read> reads, int listed) {
    }

    private ApiQueue() {
    }

    /**
     * @param sizes the queue sizes to time, ascending (e.g. 10, 100, 1000); the last is how full the queue gets
     */
    static Result run(ApiCalls api, ServeProcess s, String token, int[] sizes) throws IOException,
            InterruptedException {
        List<List<Double>> at = new ArrayList<>();
        for (int ignored : sizes) {
            at.add(new ArrayList<>());
        }
        int last = sizes[sizes.length - 1];
        for (int outstanding = 0; outstanding < last + SAMPLES; outstanding++) {
            long t0 = System.nanoTime();
            HttpResponse<String> r = api.request(s, token, outstanding);
            double ms = (System.nanoTime() - t0) / 1e6;
            if (r.statusCode() != 201) {
                throw s.failure("the queue run's request " + (outstanding + 1) + " got " + r.statusCode() + " "
                        + r.body());
            }
            for (int k = 0; k < sizes.length; k++) {
                if (outstanding >= sizes[k] && outstanding < sizes[k] + SAMPLES) {
                    at.get(k).add(ms);
                }
            }
        }
        List<Point> points = new ArrayList<>();
        for (int k = 0; k < sizes.length; k++) {
            Sampler.Timing t = ApiBenchmark.timing(at.get(k));
            points.add(new Point(sizes[k], at.get(k).size(), t.medianMs(), t.p95Ms()));
        }
        List<Read> reads = new ArrayList<>();
        int listed = -1;
        for (String path : READS) {
            for (int i = 0; i < UNTIMED_READS; i++) {
                s.expect(api.get(s, path, token), 200, "GET " + path);
            }
            List<Double> ms = new ArrayList<>();
            for (int i = 0; i < LIST_READS; i++) {
                long t0 = System.nanoTime();
                HttpResponse<String> r = api.get(s, path, token);
                ms.add((System.nanoTime() - t0) / 1e6);
                s.expect(r, 200, "GET " + path);
                if (path.equals("/api/requests")) {
                    listed = api.parse(r.body()).size();
                }
            }
            Sampler.Timing t = ApiBenchmark.timing(ms);
            reads.add(new Read(path, t.medianMs(), t.p95Ms()));
        }
        return new Result(points, reads, listed);
    }
}
