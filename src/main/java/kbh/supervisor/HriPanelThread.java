package kbh.supervisor;

import java.util.concurrent.CompletableFuture;
import java.util.function.Function;

/**
 * The HRI panel thread of Fig. 5.3.3-2: receives people's requests from
 * the HRI Panel (the console, a scenario script, or any other thread),
 * checks that the form is complete, and hands it to the service request
 * manager. Requests are taken one at a time, in arrival order.
 */
final class HriPanelThread extends InboxThread<HriPanelThread.Submission> {
    record Submission(RequestForm form, CompletableFuture<Ack> done) {
    }

    private final Function<RequestForm, CompletableFuture<Ack>> intake;

    /** @param intake the supervisor's request intake, which validates, numbers and plans a form */
    HriPanelThread(Function<RequestForm, CompletableFuture<Ack>> intake) {
        super("hri-panel");
        this.intake = intake;
    }

    CompletableFuture<Ack> submit(RequestForm form) {
        CompletableFuture<Ack> done = new CompletableFuture<>();
        post(new Submission(form, done));
        return done;
    }

    @Override
    protected void abandon(Submission s) {
        s.done().complete(Ack.refused(0, "the Executive Supervisor shut down before the request was taken", null));
    }

    @Override
    protected void handle(Submission s) {
        try {
            // Wait for the planner so that requests are planned in the order people made them.
            s.done().complete(intake.apply(s.form()).join());
        } catch (RuntimeException e) {
            s.done().completeExceptionally(e);
        }
    }
}
