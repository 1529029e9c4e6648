package kbh.server.auth;

import java.util.LinkedHashMap;
import java.util.Map;
import kbh.server.store.Store;

/**
 * The failed log-ins of ids that have no account, counted in memory as the store counts an account's
 * ({@link Store#claimLoginAttempt}), so that an unknown id is locked after the same failures and answers as a
 * locked account does: the answers do not tell which accounts exist. Only ids short enough to be an account's
 * are counted, and only the most recent {@link #MAX_IDS}, so that strangers cannot fill the memory either.
 */
final class Strangers {
    /** The most unknown ids remembered; the least recently tried is forgotten first. */
    static final int MAX_IDS = 10_000;
    /** No account id is longer (UserAdmin.idProblem): a longer one cannot be anyone's, so it is not counted. */
    static final int MAX_ID_LENGTH = 32;

    private record Count(int failed, long lockedUntil) {
    }

    private final Map<String, Count> counts = new LinkedHashMap<>(64, 0.75f, true) {
        @Override
        protected boolean removeEldestEntry(Map.Entry<String, Count> eldest) {
            return size() > MAX_IDS;
        }
    };

    /** @return the attempt's number in a row, or 0 while the id is locked; the same rules as the store's */
    synchronized Store.Claim claim(String id, long now, int max, long lockMillis) {
        if (id.length() > MAX_ID_LENGTH) {
            return new Store.Claim(1, 0);
        }
        Count c = counts.get(id);
        if (c != null && c.lockedUntil() > now) {
            return new Store.Claim(0, c.lockedUntil());
        }
        int n = (c == null || c.lockedUntil() > 0 ? 0 : c.failed()) + 1;
        counts.put(id, new Count(n, n >= max ? now + lockMillis : 0));
        return new Store.Claim(n, 0);
    }
}
