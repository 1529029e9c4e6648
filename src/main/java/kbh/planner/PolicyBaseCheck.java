package kbh.planner;

import kbh.util.KbhHome;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * Loads a Policy-Base in a separate {@code swipl} process, so that {@code kbh doctor}
 * can check several of them (their modules share names; one process holds one set).
 */
public final class PolicyBaseCheck {
    private PolicyBaseCheck() {
    }

    /**
     * @return a line saying the folder loads cleanly
     * @throws IllegalStateException with the first load error (file and line)
     */
    public static String run(Path dir) throws IOException, InterruptedException {
        Path abs = dir.toAbsolutePath().normalize();
        if (!Files.isDirectory(abs)) {
            throw new IllegalStateException("policy folder not found: " + abs);
        }
        Path loader = KbhHome.get().resolve("src/main/prolog/kbh_loader.pl");
        String goal = "use_module('" + quote(loader.toString()) + "'), kbh_load_policy_dir('" + quote(abs.toString())
                + "', E0), kbh_undefined_calls('" + quote(abs.toString()) + "', U), append(E0, U, E), exclude([M]>>(sub_string(M, _, _, _, \": warning: \"), \\+ sub_string(M, _, _, _, \": error: \")), E, Es),"
                + " length(Es, N), catch(kbh_policy_files('" + quote(abs.toString()) + "', Fs), _, Fs = []), length(Fs, NF),"
                + " format('~w ~w~n', [N, NF]), forall(member(X, Es), format('~w~n', [X])), halt";
        Process p = new ProcessBuilder("swipl", "-q", "-g", goal, "-t", "halt(1)").redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8).strip();
        if (!p.waitFor(60, TimeUnit.SECONDS)) {
            p.destroyForcibly();
            throw new IllegalStateException("loading " + abs + " took over 60 s");
        }
        String[] lines = out.split("\n");
        String[] counts = lines[0].strip().split(" ");
        if (p.exitValue() != 0 || counts.length != 2 || !counts[0].equals("0")) {
            String first = lines.length > 1 ? lines[1] : out;
            throw new IllegalStateException(first + (lines.length > 2 ? " (and " + (lines.length - 2) + " more)" : ""));
        }
        List<String> required = PolicyContract.forFolder(abs);
        if (required.isEmpty()) {
            throw new IllegalStateException(abs + " holds neither an office Policy-Base (plan_obj_delivery.P) nor a"
                    + " hospital one (sorted_service_request.P)");
        }
        List<String> missing = missing(loader, abs, required);
        if (!missing.isEmpty()) {
            throw new IllegalStateException("loads, but lacks " + PolicyContract.describe(missing) + ", which KBH calls");
        }
        List<String> unrunnable = servicesWithoutProcedure(loader, abs);
        if (!unrunnable.isEmpty()) {
            throw new IllegalStateException("loads, but the Task-Procedure Base has no task procedure for "
                    + String.join(", ", unrunnable) + " (service/1 names it; add a task_procedure/7 clause or an is_a/2"
                    + " parent in task_procedure_base.P)");
        }
        // An overlay's modules are its own and those of its bases that it does not replace.
        return counts[1] + " modules load without errors from " + abs;
    }

    private static List<String> missing(Path loader, Path dir, List<String> required)
            throws IOException, InterruptedException {
        String goal = "use_module('" + quote(loader.toString()) + "'), kbh_load_policy_dir('" + quote(dir.toString())
                + "', _), forall(member(PI, [" + String.join(",", required) + "]), (current_predicate(PI) -> true"
                + " ; format('~w~n', [PI]))), halt";
        Process p = new ProcessBuilder("swipl", "-q", "-g", goal, "-t", "halt(1)").redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8).strip();
        p.waitFor(60, TimeUnit.SECONDS);
        return out.isEmpty() ? List.of() : List.of(out.split("\n"));
    }

    /** @return the services of task_procedure_base:service/1 whose is-a chain has no task procedure */
    private static List<String> servicesWithoutProcedure(Path loader, Path dir) throws IOException, InterruptedException {
        String goal = "use_module('" + quote(loader.toString()) + "'), kbh_load_policy_dir('" + quote(dir.toString())
                + "', _), ( current_predicate(task_procedure_base:service_tasks/6) -> forall(task_procedure_base:service(S),"
                + " ( catch(task_procedure_base:service_tasks(S, by, for, from, to, _), error(existence_error("
                + "task_procedure, _), _), (format('~w~n', [S]), fail)) -> true ; true )) ; true ), halt";
        Process p = new ProcessBuilder("swipl", "-q", "-g", goal, "-t", "halt(1)").redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8).strip();
        p.waitFor(60, TimeUnit.SECONDS);
        return out.isEmpty() ? List.of() : List.of(out.split("\n"));
    }

    private static String quote(String s) {
        return s.replace("\\", "\\\\").replace("'", "\\'");
    }
}
