package kbh.server;

import com.fasterxml.jackson.core.JsonProcessingException;
import io.javalin.config.RoutesConfig;
import io.javalin.http.Context;
import java.util.List;
import java.util.Map;
import kbh.server.auth.Accounts;
import kbh.server.auth.Secrets;
import kbh.server.store.Store;

/**
 * The manager's API for accounts: list, add, remove, set a secret. The same
 * operations as {@code kbh users}, checked against the access policy's
 * manage_users.
 */
public final class UserAdmin {
    /** Reads the session of a call. */
    interface Sessions {
        Accounts.Session of(Context ctx);
    }

    /** Reads a call's JSON body. */
    interface Bodies {
        <T> T of(Context ctx, Class<T> type) throws JsonProcessingException;
    }

    /** POST /api/users. */
    public record UserBody(String user, String secret) {
    }

    /** PUT /api/users/{id}/secret: current is one's own secret now, asked when it is one's own account. */
    public record SecretBody(String user, String secret, String current) {
    }

    private final RobotControlUnit unit;
    private final Store store;

    public UserAdmin(RobotControlUnit unit, Store store) {
        this.unit = unit;
        this.store = store;
    }

    void routes(RoutesConfig r, Sessions sessions, Bodies bodies) {
        r.get("/api/users", ctx -> {
            unit.checkManager(sessions.of(ctx), "list users");
            ctx.json(store.users().stream().map(u -> Map.of("user", u.id(), "created", u.createdAt(), "locked",
                    u.lockedUntil() > System.currentTimeMillis())).toList());
        });
        r.post("/api/users", ctx -> {
            Accounts.Session s = sessions.of(ctx);
            unit.checkManager(s, "add users");
            UserBody b = bodies.of(ctx, UserBody.class);
            String id = checkedId(b.user());
            checkSecret(b.secret());
            String noRole = noRole(id, store);
            if (noRole != null) {
                throw new ApiException(422, noRole);
            }
            if (!store.addUser(id, Secrets.hash(b.secret()))) {
                throw new ApiException(409, "there is a user " + id + " already");
            }
            unit.audit(s.user(), "add user", "allowed", id);
            ctx.status(201).json(Map.of("user", id));
        });
        r.delete("/api/users/{id}", ctx -> {
            Accounts.Session s = sessions.of(ctx);
            unit.checkManager(s, "remove users");
            String id = ctx.pathParam("id");
            if (id.equals(s.user())) {
                throw new ApiException(409, "you may not remove your own account while you use it");
            }
            if (!store.removeUser(id)) {
                throw new ApiException(404, "there is no user " + id);
            }
            unit.accounts().endSessionsOf(id);
            unit.audit(s.user(), "remove user", "allowed", id);
            ctx.status(204);
        });
        r.put("/api/users/{id}/secret", ctx -> {
            Accounts.Session s = sessions.of(ctx);
            String id = ctx.pathParam("id");
            if (!id.equals(s.user())) {
                unit.checkManager(s, "set another user's secret");
            }
            SecretBody b = bodies.of(ctx, SecretBody.class);
            if (b.user() != null && !b.user().equals(id)) {
                throw new ApiException(400, "the body names " + b.user() + " but the address names " + id);
            }
            checkSecret(b.secret());
            if (id.equals(s.user())) {
                checkCurrent(s, b.current());
            }
            if (!store.setSecret(id, Secrets.hash(b.secret()))) {
                throw new ApiException(404, "there is no user " + id);
            }
            unit.accounts().endSessionsOf(id);
            unit.audit(s.user(), "set secret", "allowed", id);
            ctx.status(204);
        });
    }

    /** @return the id, or 400 when it cannot be a user id */
    static String checkedId(String id) {
        String why = idProblem(id);
        if (why != null) {
            throw new ApiException(400, why);
        }
        return id;
    }

    /** @return why a text cannot be a user id (the Policy-Base's ids are Prolog atoms), or null */
    public static String idProblem(String id) {
        if (id == null || !id.matches("[a-z][A-Za-z0-9_]{0,31}")) {
            return "a user id is a lower-case letter then up to 31 letters, digits or _ (as in the Policy-Base),"
                    + " not '" + (id == null ? "" : id) + "'";
        }
        return null;
    }

    /**
     * @return why an account for the id would be one nobody can log in to (the running server's access policy,
     *     as it last recorded, gives the id no role), with the ids it knows; null when it has a role or no server
     *     has recorded them yet
     */
    public static String noRole(String id, Store store) {
        String known = store.setting(Store.KNOWN_USERS);
        if (known == null || known.isEmpty()) {
            return null;
        }
        java.util.List<String> ids = java.util.List.of(known.split(","));
        if (ids.contains(id)) {
            return null;
        }
        String guess = kbh.util.Typos.closest(id, ids, 1);
        return "the Policy-Base the server runs gives " + id + " no role, so " + id + " could not log in"
                + (guess != null ? " (did you mean " + guess + "?)" : "") + "; it knows "
                + String.join(", ", ids.subList(0, Math.min(12, ids.size())))
                + (ids.size() > 12 ? " and " + (ids.size() - 12) + " more" : "")
                + ". Add the person to its facts first (PUT /api/facts/..., or the Policy-Base folder and kbh serve"
                + " --facts merge); nothing was changed";
    }

    /** A token alone does not change its account's secret: the person shows they know the current one. */
    private void checkCurrent(Accounts.Session s, String current) {
        if (current == null) {
            throw new ApiException(400, "to set your own secret, give the one you have now as 'current'; nothing"
                    + " was changed");
        }
        Accounts.Refused no = unit.accounts().confirm(s.user(), current);
        if (no != null) {
            String why = no.status() == 429 ? no.message() : "the current secret is not right";
            unit.audit(s.user(), "set secret", "refused", why);
            throw new ApiException(403, why + "; nothing was changed");
        }
    }

    private static void checkSecret(String secret) {
        String why = Secrets.weakness(secret);
        if (why != null) {
            throw new ApiException(400, why);
        }
    }
}
