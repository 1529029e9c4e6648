package kbh.server.store;

import java.util.List;
import java.util.stream.Collectors;

/**
 * A robot process for {@link RequestPoolKillTest}: it claims what it can from a PostgreSQL store, prints the ids on
 * one line, and then only renews its leases, a third of a lease apart, until it is killed.
 */
public final class PoolRobotProcess {
    private PoolRobotProcess() {
    }

    /** @param args the store's URL, the robot's name and the lease in milliseconds */
    public static void main(String[] args) throws InterruptedException {
        long lease = Long.parseLong(args[2]);
        try (Store store = Store.open(args[0])) {
            RequestPool pool = new RequestPool(store);
            List<RequestPool.Claimed> claimed = pool.claim(args[1], lease, 100);
            System.out.println("claimed " + claimed.stream().map(c -> String.valueOf(c.request().id()))
                    .collect(Collectors.joining(",")));
            System.out.flush();
            while (true) {
                pool.renew(args[1], lease);
                Thread.sleep(lease / 3);
            }
        }
    }
}
