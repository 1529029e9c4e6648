package kbh.bench;

import java.io.IOException;
import java.net.http.HttpResponse;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import kbh.bench.ApiBenchmark.Throughput;

/** The throughput run's load: concurrent clients posting hospital requests back to back, and its summary. */
final class ApiBurst {
    /** One POST /api/requests. */
    record Call(int client, int seq, long startNs, long endNs, int status, long id, String error) {
        double ms() {
            return (endNs - startNs) / 1e6;
        }
    }

    private ApiBurst() {
    }

    /**
     * Each client posts {@code perClient} requests back to back, all starting together; a client stops early when
     * the time limit has passed. Failed calls are recorded, not thrown.
     *
     * @param tokens one session per client
     * @param seqBase added to each call's sequence number, to tell the warm-up's calls from the measured ones
     * @throws ApiBenchmark.Failure when the clients do not finish within the limit plus a call's timeout
     */
    static List<Call> post(ApiCalls api, ServeProcess s, String[] tokens, int perClient, double limitSeconds,
            int seqBase) throws InterruptedException {
        ExecutorService pool = Executors.newFixedThreadPool(tokens.length, r -> {
            Thread t = new Thread(r, "bench-client");
            t.setDaemon(true);
            return t;
        });
        CountDownLatch go = new CountDownLatch(1);
        List<Future<List<Call>>> futures = new ArrayList<>();
        // set before the latch opens, which makes it visible to the clients
        long[] deadline = new long[1];
        for (int c = 0; c < tokens.length; c++) {
            int client = c;
            futures.add(pool.submit(() -> {
                List<Call> mine = new ArrayList<>(perClient);
                go.await();
                for (int i = 0; i < perClient && System.nanoTime() < deadline[0]; i++) {
                    // a number of its own for every call of the run (warm-up and measured), so that no request
                    // repeats an outstanding one: the Policy-Base refuses such a duplicate
                    int n = (seqBase == 0 ? 0 : ApiCalls.DISTINCT / 2) + client * perClient + i;
                    mine.add(call(api, s, tokens[client], client, seqBase + i, n));
                }
                return mine;
            }));
        }
        deadline[0] = System.nanoTime() + (long) (limitSeconds * 1e9);
        go.countDown();
        pool.shutdown();
        long bound = (long) Math.min(limitSeconds + ApiCalls.CALL_TIMEOUT.toSeconds() + 10, 3600);
        if (!pool.awaitTermination(bound, TimeUnit.SECONDS)) {
            pool.shutdownNow();
            throw s.failure("the clients did not finish within " + bound + " s (a call hangs beyond its "
                    + ApiCalls.CALL_TIMEOUT.toSeconds() + " s timeout?)");
        }
        List<Call> all = new ArrayList<>();
        for (Future<List<Call>> f : futures) {
            try {
                all.addAll(f.get());
            } catch (ExecutionException e) {
                throw s.failure("a client failed: " + e.getCause());
            }
        }
        return all;
    }

    private static Call call(ApiCalls api, ServeProcess s, String token, int client, int seq, int patient) {
        long t0 = System.nanoTime();
        try {
            HttpResponse<String> r = api.request(s, token, patient);
            long t1 = System.nanoTime();
            if (r.statusCode() == 201) {
                return new Call(client, seq, t0, t1, 201, api.parse(r.body()).path("id").asLong(), null);
            }
            return new Call(client, seq, t0, t1, r.statusCode(), 0, r.statusCode() + " " + r.body());
        } catch (IOException e) {
            return new Call(client, seq, t0, System.nanoTime(), -1, 0, e.toString());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return new Call(client, seq, t0, System.nanoTime(), -1, 0, "interrupted");
        }
    }

    /**
     * Rates and latencies of the accepted calls, overall and in their first and last tenths, to show how both change
     * as the plan grows.
     *
     * @param start when the clients were let go (System.nanoTime)
     * @param end when the last call ended
     * @param stopped whether the time limit cut the run short
     * @return the summary, without the checks of the server's state (distinctIds and planned are -1)
     */
    static Throughput summarize(int clients, int warmupPosted, int planBefore, List<Call> calls, long start,
            long end, boolean stopped) {
        List<Call> ok = calls.stream().filter(c -> c.status() == 201).sorted(Comparator.comparingLong(Call::endNs))
                .toList();
        int n = ok.size();
        double wall = Math.max(1e-9, (end - start) / 1e9);
        double[] deciles = new double[10];
        long prev = start;
        for (int d = 0; d < 10 && n >= 10; d++) {
            int last = (int) Math.round((d + 1) * n / 10.0) - 1;
            int first = (int) Math.round(d * n / 10.0);
            long at = ok.get(last).endNs();
            deciles[d] = (last - first + 1) / Math.max(1e-9, (at - prev) / 1e9);
            prev = at;
        }
        int tenth = Math.max(1, n / 10);
        double firstRate = n == 0 ? 0 : tenth / Math.max(1e-9, (ok.get(tenth - 1).endNs() - start) / 1e9);
        double lastRate = n == 0 ? 0 : tenth / Math.max(1e-9,
                (ok.get(n - 1).endNs() - (n > tenth ? ok.get(n - tenth - 1).endNs() : start)) / 1e9);
        List<Call> byStart = ok.stream().sorted(Comparator.comparingLong(Call::startNs)).toList();
        Sampler.Timing all = timing(ok);
        Sampler.Timing firstT = timing(byStart.subList(0, Math.min(tenth, n)));
        Sampler.Timing lastT = timing(byStart.subList(Math.max(0, n - tenth), n));
        double max = ok.stream().mapToDouble(Call::ms).max().orElse(Double.NaN);
        return new Throughput(clients, warmupPosted, planBefore, calls.size(), n, statuses(calls),
                firstErrors(calls), wall, n / wall, firstRate, lastRate, deciles, all.medianMs(), all.p95Ms(), max,
                firstT.medianMs(), lastT.medianMs(), stopped, -1, -1);
    }

    private static Sampler.Timing timing(List<Call> calls) {
        return ApiBenchmark.timing(calls.stream().map(Call::ms).toList());
    }

    /** @return how many calls got each HTTP status (-1: no answer) */
    static Map<Integer, Integer> statuses(List<Call> calls) {
        Map<Integer, Integer> m = new TreeMap<>();
        calls.forEach(c -> m.merge(c.status(), 1, Integer::sum));
        return m;
    }

    /** @return the first five distinct errors, enough to tell what went wrong without flooding the report */
    static List<String> firstErrors(List<Call> calls) {
        return calls.stream().filter(c -> c.error() != null).map(Call::error).distinct().limit(5).toList();
    }
}
