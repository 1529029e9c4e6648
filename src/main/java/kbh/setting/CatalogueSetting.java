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
    private final Place start;
    private final boolean plansRounds;
    private final List<String> services;
    private final java.util.Map<String, String> words = new java.util.LinkedHashMap<>();
    /** The Task-Procedure Base's console words (medicine to deliverMedicine, ...), read once. */
    private final java.util.Map<String, String> consoleWords;
    private final kbh.planner.AccessPolicy access;
    private final List<String> categories;

    /**
     * @param start the start point, resolved in the world
     * @param kb the loaded Policy-Base: its folder's kbh_setting.P names the setting
     */
    protected CatalogueSetting(Place start, TaskProcedureBase catalogue, kbh.planner.KBPlanner kb) {
        kbh.planner.SettingFolder folder = kbh.planner.SettingFolder.read(kb.policyDir());
        this.name = folder.name();
        this.title = folder.title();
        this.contract = folder.contract().word();
        this.consoleWords = catalogue.consoleWords();
        this.access = kbh.planner.AccessPolicy.ifPresent(kb);
        this.categories = catalogue.categories();
        this.start = start;
        this.plansRounds = catalogue.replanning().equals("round");
        this.services = catalogue.services();
        services.forEach(s -> words.put(s, catalogue.words(s)));
    }

    @Override
    public final String serviceWords(String service) {
        return words.getOrDefault(service, service);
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
