package kbh.supervisor;

import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.locks.LockSupport;
import kbh.service.Command;

/**
 * A question posted to the planner thread, its answer picked up on a later tick: no thread joins another. It
 * needs no resource, and takes no physics step while it waits (simulated time stands still, so the timeline does
 * not depend on how fast this machine plans).
 */
final class AnswerCommand<T> implements Command {
    /** How long a tick without an answer rests before the next look, nanoseconds. */
    private static final long LOOK_AGAIN_NANOS = 20_000;
    private final String name;
    private final CompletableFuture<T> question;

    AnswerCommand(String name, CompletableFuture<T> question) {
        this.name = name;
        this.question = question;
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public Set<Resource> requirements() {
        return Set.of();
    }

    @Override
    public Tick execute() {
        if (question.isDone()) {
            return Tick.DONE;
        }
        LockSupport.parkNanos(LOOK_AGAIN_NANOS);
        return Tick.WAITING;
    }

    /**
     * @return the answer, once the command is done
     * @throws java.util.concurrent.CompletionException when the planner thread failed to answer
     */
    T answer() {
        return question.getNow(null);
    }
}
