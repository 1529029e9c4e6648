package kbh.server.store;

import kbh.server.store.Store.RequestRow;

/** The requests the store's tests write: one place that builds a {@link RequestRow}, whatever fields it grows. */
final class TestRequests {
    private TestRequests() {
    }

    /** @return an accepted request from femaleWard to maleWard for p02, with the office's item fields as given */
    static RequestRow accepted(long id, String service, String by, String item, Boolean confidential, Boolean urgent) {
        return new RequestRow(id, service, by, "p02", "femaleWard", "maleWard", item, confidential, urgent, "accepted",
                null, null);
    }

    /**
     * @return the URL of a new database of the cluster holding {@code n} accepted requests, ids 1 to n (here, not in
     *     a test class: using one would start its cluster)
     */
    static String database(PostgresCluster pg, int n) {
        String url = pg.newDatabase();
        try (Store s = Store.open(url)) {
            for (long id = 1; id <= n; id++) {
                s.insertRequest(accepted(id, "provideInfo", "p02", null, null, null), 1, id);
            }
        }
        return url;
    }
}
