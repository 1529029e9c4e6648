package kbh.util;

import java.util.Collection;
import java.util.Locale;

/**
 * The one suggester of KBH: the known word nearest to a mistyped one, for every "did you mean" a person reads
 * (the console's commands, and at the supervisor's one door the services, people, places and categories of a
 * request, the same for every front-end).
 */
public final class Typos {
    /** Longer than any word a person types: a pasted page is no typo, and its distance would cost seconds. */
    public static final int MAX_TYPO_LENGTH = 32;

    private Typos() {
    }

    /** @return the name nearest to a mistyped word (edit distance 2 or less, case ignored), or null */
    public static String closest(String word, Collection<String> names) {
        return closest(word, names, 2);
    }

    /**
     * @param maxDistance the most edits a typo may have: people's ids are short, and "p99" is no typo of "p01"
     * @return the name nearest to a mistyped word, case ignored (the first of equally near ones), or null
     */
    public static String closest(String word, Collection<String> names, int maxDistance) {
        if (word == null || word.length() > MAX_TYPO_LENGTH) {
            return null;
        }
        String w = word.toLowerCase(Locale.ROOT);
        String best = null;
        int bestD = maxDistance + 1;
        for (String n : names) {
            int d = distance(w, n.toLowerCase(Locale.ROOT));
            if (d < bestD) {
                bestD = d;
                best = n;
            }
        }
        return best;
    }

    /**
     * @return every name as near as the nearest to a mistyped word (within maxDistance, case ignored), in the
     *     names' order: "p0e" is as near to p01 as to p02, and a guess must not pick one of them for the person
     */
    public static java.util.List<String> nearest(String word, Collection<String> names, int maxDistance) {
        java.util.List<String> out = new java.util.ArrayList<>();
        if (word == null || word.length() > MAX_TYPO_LENGTH) {
            return out;
        }
        String w = word.toLowerCase(Locale.ROOT);
        int bestD = maxDistance + 1;
        for (String n : names) {
            int d = distance(w, n.toLowerCase(Locale.ROOT));
            if (d < bestD) {
                bestD = d;
                out.clear();
            }
            if (d == bestD && d <= maxDistance) {
                out.add(n);
            }
        }
        return out;
    }

    /** Levenshtein distance, two rows. */
    private static int distance(String a, String b) {
        int[] prev = new int[b.length() + 1];
        int[] cur = new int[b.length() + 1];
        for (int j = 0; j <= b.length(); j++) {
            prev[j] = j;
        }
        for (int i = 1; i <= a.length(); i++) {
            cur[0] = i;
            for (int j = 1; j <= b.length(); j++) {
                int sub = prev[j - 1] + (a.charAt(i - 1) == b.charAt(j - 1) ? 0 : 1);
                cur[j] = Math.min(sub, Math.min(prev[j] + 1, cur[j - 1] + 1));
            }
            int[] t = prev;
            prev = cur;
            cur = t;
        }
        return prev[b.length()];
    }
}
