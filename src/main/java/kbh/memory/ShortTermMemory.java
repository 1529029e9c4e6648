package kbh.memory;

import java.time.LocalDate;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;

/**
 * The Memory Manager's Short-Term Memory (section 4.2): the experiences of this shift, in memory, each archived in
 * the Long-Term Memory as it arrives (step 17). Recall (steps 6-9) goes through here to the Long-Term Memory,
 * which holds this shift's experiences beside the earlier ones. Thread-safe.
 */
public final class ShortTermMemory {
    private final LongTermMemory ltm;
    private final Supplier<LocalDate> today;
    private final int shift;
    private final List<Experience> shiftExperiences = new ArrayList<>();
    private volatile int version;

    /**
     * @param today the wall-clock date an archived record is stamped with (retention only; never read by a run)
     */
    ShortTermMemory(LongTermMemory ltm, Supplier<LocalDate> today) {
        this.ltm = ltm;
        this.today = today;
        this.shift = ltm.nextShift();
    }

    /** @return this shift's number on the memory, from 1 */
    public int shift() {
        return shift;
    }

    /** Keeps an experience of this shift and archives it in the Long-Term Memory. */
    synchronized void remember(Experience e) {
        shiftExperiences.add(e);
        ltm.archive(e, today.get());
        version++;
    }

    /** @return this shift's experiences so far, in the order they ended */
    public synchronized List<Experience> experiences() {
        return List.copyOf(shiftExperiences);
    }

    /** @return a number that changes each time an experience is remembered */
    public int version() {
        return version;
    }

    /** @return the learned duration of one leg, or null when nothing is known of it */
    public Recall.LegDuration legDuration(String from, String to) {
        return ltm.legDuration(from, to);
    }

    /** @return every learned leg duration */
    public List<Recall.LegDuration> legDurations() {
        return ltm.legDurations();
    }

    /** @return how often each receiver was absent, by hour of the simulated day */
    public List<Recall.AbsenceRate> absenceRates() {
        return ltm.absenceRates();
    }

    /** @return each receiver's last hand-over attempts, most recent first */
    public List<Recall.RecentHandOver> recentHandOvers(int perPerson) {
        return ltm.recentHandOvers(perPerson);
    }
}
