package kbh.setting;

import java.util.List;
import kbh.planner.TaskProcedureBase;
import kbh.supervisor.Setting;
import kbh.world.Place;

/**
 * What every setting reads from its Task-Procedure Base once, before the
 * supervisor's threads start (every thread asks it; the answers do not
 * change while a Policy-Base is loaded): its services and how it re-plans;
 * and where the robot starts.
 */
public abstract class CatalogueSetting implements Setting {
    private final String name;
    private final String title;
    private final String contract;
    private final kbh.service.OutcomeWords outcomes;
    private final Place start;
    private final boolean plansRounds;
    private final List<String> services;
    private final java.util.Map<String, String> words = new java.util.LinkedHashMap<>();
    /** The Task-Procedure Base's console words (medicine to deliverMedicine, ...), read once. */
    private final java.util.Map<String, String> consoleWords;
    private final kbh.planner.AccessPolicy access;
    private final List<String> categories;
    private final TaskProcedureBase catalogue;

    /**
     * @param start the start point, resolved in the world
     * @param kb the loaded Policy-Base: its folder's kbh_setting.P names the setting
     */
    protected CatalogueSetting(Place start, TaskProcedureBase catalogue, kbh.planner.KBPlanner kb) {
        kbh.planner.SettingFolder folder = kbh.planner.SettingFolder.read(kb.policyDir());
        this.name = folder.name();
        this.title = folder.title();
        this.contract = folder.contract().word();
        this.plansRounds = catalogue.replanning().equals("round");
        this.outcomes = new kbh.service.OutcomeWords(folder.outcomeWords(), plansRounds);
        this.consoleWords = catalogue.consoleWords();
        this.catalogue = catalogue;
        this.access = kbh.planner.AccessPolicy.ifPresent(kb);
        this.categories = catalogue.categories();
        this.start = start;
        this.services = catalogue.services();
        services.forEach(s -> words.put(s, catalogue.words(s)));
    }

    @Override
    public final String serviceWords(String service) {
        return words.getOrDefault(service, service);
    }

    /**
     * The change-location tasks of a request, each a hand-over where the Policy-Base's hand-over policy names
     * its kind (take, hand, meet, ...: the Task-Procedure Base's), with whom it changes hands: the person the
     * setting's policy says the robot meets there, else the requester at the first task and the person served
     * at the last.
     *
     * @param metAt whom the setting's Policy-Base says the robot meets at a task (from 0), or null for nobody named
     */
    protected final List<kbh.service.ChangeLocation> changeLocations(kbh.supervisor.Request r,
            List<TaskProcedureBase.Step> steps, kbh.planner.HandOverPolicy handOvers,
            java.util.function.IntFunction<String> metAt) {
        List<kbh.service.ChangeLocation> tasks = new java.util.ArrayList<>();
        for (int i = 0; i < steps.size(); i++) {
            TaskProcedureBase.Step s = steps.get(i);
            String with = null;
            if (handOvers.namesHandOver(r.service(), catalogue.taskKind(r.service(), i))) {
                String met = metAt.apply(i);
                with = met != null ? met : i == steps.size() - 1 ? r.requestedFor() : r.requestedBy();
            }
            tasks.add(new kbh.service.ChangeLocation(s.place(), s.purpose(), with));
        }
        return tasks;
    }

    @Override
    public final String serviceNamed(String word) {
        for (String s : services) {
            if (s.equalsIgnoreCase(word)) {
                return s;
            }
        }
        for (java.util.Map.Entry<String, String> e : consoleWords.entrySet()) {
            if (e.getKey().equalsIgnoreCase(word) && services.contains(e.getValue())) {
                return e.getValue();
            }
        }
        return null;
    }

    @Override
    public final String consoleWord(String service) {
        return consoleWords.entrySet().stream().filter(e -> e.getValue().equals(service)).map(java.util.Map.Entry::getKey)
                .findFirst().orElse(null);
    }

    /** @return the console's words for services (medicine to deliverMedicine, ...), from the Task-Procedure Base */
    public final java.util.Map<String, String> consoleWords() {
        return consoleWords;
    }

    @Override
    public final List<String> categories() {
        return categories;
    }

    @Override
    public final kbh.planner.AccessPolicy accessPolicy() {
        return access;
    }

    /** @return the one vocabulary of what becomes of a task on arrival, with the folder's own words */
    protected final kbh.service.OutcomeWords outcomes() {
        return outcomes;
    }

    @Override
    public final String contract() {
        return contract;
    }

    @Override
    public final String title() {
        return title;
    }

    @Override
    public final String name() {
        return name;
    }

    @Override
    public final Place startPoint() {
        return start;
    }

    @Override
    public final boolean plansRounds() {
        return plansRounds;
    }

    @Override
    public final List<String> services() {
        return services;
    }
}
