package kbh.server;

import com.fasterxml.jackson.core.JsonProcessingException;
import io.javalin.config.RoutesConfig;
import io.javalin.http.Context;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import kbh.planner.PolicyException;
import kbh.planner.StoredFacts;
import kbh.server.auth.Accounts;
import kbh.server.store.Store;
import kbh.server.store.StoreException;

/**
 * The person/user/room facts of the Policy-Base kept in the data folder
 * (access_policy:stored_facts/3): at the first start they are imported from
 * the Policy-Base folder; at every start the data folder's facts take the
 * place of the folder's; who may manage users edits them through the API,
 * and an edit is stored, then put in force on the planner thread between two
 * planning calls (the next plan, log-in and panel use it).
 */
public final class FactsAdmin {
    /** PUT /api/facts/{module}/{name}/{key}. */
    public record FactBody(String fact) {
    }

    /** What was stored. */
    public record FactReply(String kind, String key, String fact, String applies) {
    }

    private final StoredFacts facts;
    private final Store store;

    public FactsAdmin(StoredFacts facts, Store store) {
        this.facts = facts;
        this.store = store;
    }

    /** What a start does with the data folder's stored facts when the Policy-Base folder has facts of its own. */
    public enum AtStart {
        /** The data folder's facts stand; the folder's are not read (its new people cannot log in). */
        KEEP,
        /** The folder's facts replace the stored ones (edits made through the API are dropped). */
        REPLACE,
        /** The stored facts stand, and each of the folder's facts whose key the store lacks is added: loses nothing. */
        MERGE
    }

    /** Called on the planner thread after the facts in force changed (the server records whom the policy knows). */
    private Runnable afterChange = () -> { };

    /** @param r what to do after each change of the facts in force, on the planner thread */
    public void afterChange(Runnable r) {
        this.afterChange = r;
    }

    /**
     * Imports the stored kinds at the first start; at a later one, puts the data folder's facts in place of the
     * Policy-Base folder's as {@code mode} says. Call it after the Policy-Base is loaded and before the setting
     * reads its people.
     *
     * @return one line per kind saying where its facts came from
     * @throws StoreException when a stored fact no longer reads (a hand-edited database)
     */
    public List<String> applyAtStart(AtStart mode) {
        List<String> said = new ArrayList<>();
        for (StoredFacts.Kind k : facts.kinds()) {
            List<Store.FactRow> folder = new ArrayList<>();
            for (String text : facts.current(k)) {
                folder.add(new Store.FactRow(k.label(), facts.read(k, text).key(), text));
            }
            if (!store.hasFacts(k.label()) || mode == AtStart.REPLACE) {
                boolean first = !store.hasFacts(k.label());
                for (Store.FactRow f : store.facts(k.label())) {
                    store.removeFact(k.label(), f.key());
                }
                store.importFacts(k.label(), folder);
                store.putSetting("imported " + k.label(), String.valueOf(folder.size()));
                said.add(k.label() + ": " + folder.size() + " facts " + (first ? "imported from" : "replaced by those of")
                        + " the Policy-Base folder");
                continue;
            }
            List<String> added = new ArrayList<>();
            if (mode == AtStart.MERGE) {
                java.util.Set<String> stored = new java.util.HashSet<>();
                store.facts(k.label()).forEach(f -> stored.add(f.key()));
                for (Store.FactRow f : folder) {
                    if (!stored.contains(f.key())) {
                        store.putFact(k.label(), f.key(), f.text());
                        added.add(f.key());
                    }
                }
            }
            List<String> texts = new ArrayList<>();
            for (Store.FactRow f : store.facts(k.label())) {
                try {
                    texts.add(facts.read(k, f.text()).text());
                } catch (PolicyException e) {
                    throw new StoreException("the data folder's " + e.getMessage() + " (key " + f.key() + ")");
                }
            }
            facts.replace(k, texts);
            said.add(k.label() + ": " + (texts.size() - added.size()) + " facts from the data folder"
                    + (added.isEmpty() ? "" : ", " + added.size() + " added from the Policy-Base folder ("
                            + String.join(", ", added.subList(0, Math.min(5, added.size())))
                            + (added.size() > 5 ? ", ..." : "") + ")")
                    + " (--facts " + mode.name().toLowerCase(java.util.Locale.ROOT) + ")");
        }
        return said;
    }

    void routes(RoutesConfig r, UserAdmin.Sessions sessions, UserAdmin.Bodies bodies, RobotControlUnit unit) {
        r.get("/api/facts", ctx -> {
            unit.checkManager(sessions.of(ctx), "read the stored facts");
            Map<String, List<String>> out = new LinkedHashMap<>();
            for (StoredFacts.Kind k : facts.kinds()) {
                out.put(k.label(), store.facts(k.label()).stream().map(Store.FactRow::text).toList());
            }
            ctx.json(out);
        });
        r.put("/api/facts/{module}/{name}/{key}", ctx -> {
            Accounts.Session s = sessions.of(ctx);
            unit.checkManager(s, "edit the stored facts");
            StoredFacts.Kind k = kind(ctx);
            FactBody b = bodies.of(ctx, FactBody.class);
            if (b.fact() == null || b.fact().isBlank()) {
                throw new ApiException(400, "the body needs {\"fact\": \"" + k.name() + "(...)\"}");
            }
            StoredFacts.Fact f;
            try {
                f = facts.read(k, b.fact());
            } catch (PolicyException e) {
                throw new ApiException(422, e.getMessage());
            }
            String key = ctx.pathParam("key");
            if (!f.key().equals(key)) {
                throw new ApiException(422, "the fact's first argument is " + f.key() + ", not " + key
                        + " as the address says");
            }
            boolean replaced = store.putFact(k.label(), key, f.text());
            inForce(unit, k);
            unit.audit(s.user(), replaced ? "edit fact" : "add fact", "allowed", f.text());
            ctx.status(replaced ? 200 : 201).json(new FactReply(k.label(), key, f.text(), "now"));
        });
        r.delete("/api/facts/{module}/{name}/{key}", ctx -> {
            Accounts.Session s = sessions.of(ctx);
            unit.checkManager(s, "edit the stored facts");
            StoredFacts.Kind k = kind(ctx);
            if (!store.removeFact(k.label(), ctx.pathParam("key"))) {
                throw new ApiException(404, "there is no " + k.label() + " fact " + ctx.pathParam("key"));
            }
            inForce(unit, k);
            unit.audit(s.user(), "remove fact", "allowed", k.label() + " " + ctx.pathParam("key"));
            ctx.status(204);
        });
    }

    /** Puts the stored facts of a kind in place of the Policy-Base's, on the planner thread. */
    private void inForce(RobotControlUnit unit, StoredFacts.Kind k) {
        List<String> texts = store.facts(k.label()).stream().map(Store.FactRow::text).toList();
        unit.changeKnowledge(() -> {
            facts.replace(k, texts);
            afterChange.run();
        }, "put the new " + k.label() + " facts in force");
    }

    private StoredFacts.Kind kind(Context ctx) {
        for (StoredFacts.Kind k : facts.kinds()) {
            if (k.module().equals(ctx.pathParam("module")) && k.name().equals(ctx.pathParam("name"))) {
                return k;
            }
        }
        throw new ApiException(404, "the server keeps no " + ctx.pathParam("module") + ":" + ctx.pathParam("name")
                + " facts; it keeps " + String.join(", ", facts.kinds().stream().map(StoredFacts.Kind::label)
                        .toList()));
    }
}
