package kbh.memory;

import java.nio.file.Path;
import java.time.LocalDate;
import java.util.List;
import java.util.function.Supplier;
import kbh.planner.MemoryFacts;

/**
 * The Memory Manager of the thesis's architecture (sections 4.1, 4.2; its first future work, chapter 6): a
 * Short-Term Memory of this shift's service experiences over a Long-Term Memory that keeps them all, the recorder
 * the Service Coordinator and the Executive Supervisor report to, and the experiences given to the Policy-Base as
 * the facts of {@code memory_facts} before each planning call.
 */
public final class MemoryManager implements AutoCloseable {
    /** How many of a receiver's last hand-over attempts the Policy-Base sees. */
    public static final int RECENT_HAND_OVERS = ExperienceTables.KEPT_RECENT;
    /** The default retention limit, in days. */
    public static final int DEFAULT_RETENTION_DAYS = 90;

    private final LongTermMemory ltm;
    private final ShortTermMemory stm;
    private final ExperienceRecorder recorder;
    private final int pruned;
    private MemoryFacts knowledge;
    private int taught = -1;

    private MemoryManager(LongTermMemory ltm, Supplier<LocalDate> today, int pruned) {
        this.ltm = ltm;
        this.stm = new ShortTermMemory(ltm, today);
        this.recorder = new ExperienceRecorder(stm);
        this.pruned = pruned;
    }

    /**
     * Opens a memory file (or a {@code kbh serve} data folder's database) and prunes what is older than the
     * retention limit.
     *
     * @param today the wall-clock date: for retention and the records' dates only, never for a run
     * @throws MemoryException naming the file
     */
    public static MemoryManager open(Path file, int retentionDays, Supplier<LocalDate> today) {
        return open(LongTermMemory.open(file), retentionDays, today);
    }

    /**
     * Takes an open Long-Term Memory (one on PostgreSQL: {@link LongTermMemory#onPostgresql}) and prunes what is
     * older than the retention limit; closing the manager closes it.
     */
    public static MemoryManager open(LongTermMemory ltm, int retentionDays, Supplier<LocalDate> today) {
        try {
            int pruned = ltm.prune(retentionDays, today.get());
            return new MemoryManager(ltm, today, pruned);
        } catch (RuntimeException e) {
            ltm.close();
            throw e;
        }
    }

    /** @return an empty memory in this process only: a headless run without --memory starts from nothing */
    public static MemoryManager empty() {
        return new MemoryManager(LongTermMemory.inMemory(), LocalDate::now, 0);
    }

    /** @return how many experiences the retention limit erased on opening */
    public int pruned() {
        return pruned;
    }

    /** @return where the Long-Term Memory is kept */
    public String where() {
        return ltm.where();
    }

    /** @return the Short-Term Memory */
    public ShortTermMemory stm() {
        return stm;
    }

    /** @return where experiences are reported as they happen */
    public ExperienceRecorder recorder() {
        return recorder;
    }

    /** From now on the experiences are given to this Policy-Base before each planning call. */
    public synchronized void teach(MemoryFacts kb) {
        this.knowledge = kb;
        this.taught = -1;
    }

    /**
     * Before a planning call (planner thread): the Policy-Base's {@code memory_facts} are replaced when an
     * experience was remembered since the last time.
     */
    public synchronized void beforePlanning() {
        if (knowledge == null || taught == stm.version()) {
            return;
        }
        taught = stm.version();
        knowledge.replace(
                stm.legDurations().stream().map(l -> new MemoryFacts.LegDuration(l.from(), l.to(), l.meanSeconds(),
                        l.count())).toList(),
                stm.absenceRates().stream().map(a -> new MemoryFacts.AbsenceRate(a.person(), a.hourOfDay(), a.rate(),
                        a.count())).toList(),
                stm.recentHandOvers(RECENT_HAND_OVERS).stream().map(r -> new MemoryFacts.RecentHandOver(r.person(),
                        r.ago(), r.present())).toList());
    }

    /** @return every experience the Long-Term Memory holds */
    public List<LongTermMemory.Stored> stored() {
        return ltm.experiences();
    }

    @Override
    public void close() {
        ltm.close();
    }
}
