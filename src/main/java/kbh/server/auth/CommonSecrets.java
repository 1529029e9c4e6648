package kbh.server.auth;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.util.HashSet;
import java.util.Locale;
import java.util.Set;

/** The secrets too common to be set (the resource common-secrets.txt beside this class says where they are from). */
final class CommonSecrets {
    private static final String RESOURCE = "common-secrets.txt";
    private static final Set<String> LIST = load();

    private CommonSecrets() {
    }

    /** @return true when the secret is on the list, whatever its case */
    static boolean contains(String secret) {
        return LIST.contains(secret.toLowerCase(Locale.ROOT));
    }

    private static Set<String> load() {
        try (InputStream in = CommonSecrets.class.getResourceAsStream(RESOURCE)) {
            if (in == null) {
                // A wiring bug (a jar built without its resources): refuse to run rather than accept any secret.
                throw new IllegalStateException("the list of common secrets " + RESOURCE + " is missing from the"
                        + " build; rebuild KBH with mvn package");
            }
            Set<String> out = new HashSet<>();
            for (String line : new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8)).lines()
                    .toList()) {
                if (!line.isBlank() && !line.startsWith("#")) {
                    out.add(line.strip().toLowerCase(Locale.ROOT));
                }
            }
            return Set.copyOf(out);
        } catch (IOException e) {
            throw new IllegalStateException("the list of common secrets " + RESOURCE + " cannot be read: "
                    + e.getMessage());
        }
    }
}
