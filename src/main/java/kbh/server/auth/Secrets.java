package kbh.server.auth;

import at.favre.lib.crypto.bcrypt.BCrypt;
import java.security.SecureRandom;
import java.util.Base64;

/** Secrets are kept only as slow salted bcrypt hashes; fresh ones and tokens come from a strong random source. */
public final class Secrets {
    /** bcrypt's cost: 2^10 rounds, OWASP's floor; a check took 64 ms (median of 21) on this machine, 2026-12-15. */
    private static final int COST = 10;
    /** The shortest secret a user may set. */
    public static final int MIN_LENGTH = 8;
    /** bcrypt reads at most 72 bytes; a longer secret would be cut silently, so it is refused. */
    public static final int MAX_BYTES = 72;

    private static final SecureRandom RANDOM = new SecureRandom();
    /** The hash checked for an unknown user, so that a wrong id costs as long as a wrong secret. */
    private static final String DUMMY = hash("not a secret of anyone");

    private Secrets() {
    }

    /** @return the bcrypt hash of a secret, with a fresh salt */
    public static String hash(String secret) {
        return BCrypt.withDefaults().hashToString(COST, secret.toCharArray());
    }

    /** @return true when the secret matches the hash; a null hash (no such user) costs the same and fails */
    public static boolean verify(String secret, String hash) {
        // bcrypt reads no more than 72 bytes and this library refuses more: no such secret was ever set.
        boolean tooLong = secret.getBytes(java.nio.charset.StandardCharsets.UTF_8).length > MAX_BYTES;
        String checked = tooLong ? "too long to be anyone's secret" : secret;
        boolean ok = BCrypt.verifyer().verify(checked.toCharArray(), hash == null || tooLong ? DUMMY : hash).verified;
        return ok && hash != null && !tooLong;
    }

    /** @return why a new secret is not acceptable, or null */
    public static String weakness(String secret) {
        if (secret == null || secret.length() < MIN_LENGTH) {
            return "a secret needs at least " + MIN_LENGTH + " characters";
        }
        if (secret.getBytes(java.nio.charset.StandardCharsets.UTF_8).length > MAX_BYTES) {
            return "a secret may have at most " + MAX_BYTES + " bytes (bcrypt reads no more)";
        }
        if (secret.chars().anyMatch(Character::isISOControl)) {
            return "a secret may not contain control characters";
        }
        if (CommonSecrets.contains(secret)) {
            return "this secret is one of the most common ones, which are guessed first: choose another";
        }
        return null;
    }

    /** @return a fresh secret of 16 random characters, for a new account */
    public static String generate() {
        return random(12);
    }

    /** @return an unguessable session token (256 random bits) */
    public static String token() {
        return random(32);
    }

    private static String random(int bytes) {
        byte[] b = new byte[bytes];
        RANDOM.nextBytes(b);
        return Base64.getUrlEncoder().withoutPadding().encodeToString(b);
    }
}
