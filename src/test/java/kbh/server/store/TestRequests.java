package kbh.server.store;

import kbh.server.store.Store.RequestRow;

/** The requests the store's tests write: one place that builds a {@link RequestRow}, whatever fields it grows. */
final class TestRequests {
    private TestRequests() {
    }

    /** @return an accepted request from femaleWard to maleWard for p02, with the office's item fields as given */
    static RequestRow accepted(long id, String service, String by, String item, Boolean confidential, Boolean urgent) {
        return new RequestRow(id, service, by, "p02", "femaleWard", "maleWard", item, confidential, urgent, "accepted",
                null);
    }
}
