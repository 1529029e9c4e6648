package kbh.bench;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.OutputStreamWriter;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import kbh.util.KbhHome;

/**
 * The {@code swipl} backend of the office planner benchmark: one {@code swipl} process running
 * {@code src/main/prolog/bench/bench_planner.pl} on a Policy-Base folder, asked one point at a time.
 *
 * <p>Why one point at a time: the JPL backend measures a point, then this driver measures the same point, so
 * that the JPL/swipl ratio of a point compares two runs made within seconds of each other. On a shared machine
 * the speed drifts by 1.5x and more within a minute (other processes, a busy hyperthread sibling); a sweep that
 * ran every JPL point first and every swipl point after it compared different minutes.
 */
final class SwiplDriver implements AutoCloseable {
    private final Process proc;
    private final Writer toDriver;
    private final BufferedReader fromDriver;
    private final Path errFile;
    private final Path kbDir;
    private final Map<String, Path> factsFiles = new HashMap<>();
    private final List<String> other = new ArrayList<>();

    /**
     * Starts the driver and waits until it has loaded the Policy-Base.
     *
     * @param swipl the swipl command
     * @param policyDir the Policy-Base folder it loads
     * @param kbDir folder for the facts files of the points (kb-PERSONS-OBJECTS.P) and the driver's stderr
     * @param sampler the repetition rule, the same as the Java side's
     */
    SwiplDriver(String swipl, Path policyDir, Path kbDir, Sampler sampler) throws IOException {
        this.kbDir = kbDir;
        List<String> cmd = new ArrayList<>(List.of(swipl,
                KbhHome.get().resolve("src/main/prolog/bench/bench_planner.pl").toString(), policyDir.toString(), "-"));
        cmd.addAll(sampler.driverArgs());
        errFile = Files.createTempFile(kbDir, "swipl-", ".err");
        proc = new ProcessBuilder(cmd).redirectError(errFile.toFile()).start();
        toDriver = new OutputStreamWriter(proc.getOutputStream(), StandardCharsets.UTF_8);
        fromDriver = new BufferedReader(new InputStreamReader(proc.getInputStream(), StandardCharsets.UTF_8));
        String line = nextLine(l -> l.equals("ready"));
        if (line == null) {
            throw failed();
        }
    }

    /**
     * Measures one point: writes its knowledge base (once per persons x objects) and asks the driver.
     *
     * @return the driver's timing of the point
     */
    Sampler.Timing measure(PlannerBenchmark.Point p, OfficeKb kb) throws IOException {
        String key = p.persons() + "-" + p.objects();
        Path f = factsFiles.get(key);
        if (f == null) {
            f = kbDir.resolve("kb-" + key + ".P");
            Files.writeString(f, kb.toPrologFacts(), StandardCharsets.UTF_8);
            factsFiles.put(key, f);
        }
        toDriver.write("point(" + p.set().label() + "," + p.persons() + "," + p.objects() + ","
                + OfficeKb.q(f.toString()) + ",(" + p.set().goal() + ")).\n");
        toDriver.flush();
        String prefix = p.set().label() + "," + p.persons() + "," + p.objects() + ",swipl,";
        String line = nextLine(l -> l.startsWith(prefix) && l.split(",").length == 7);
        if (line == null) {
            throw failed();
        }
        String[] c = line.split(",");
        return new Sampler.Timing(Integer.parseInt(c[4]), Double.parseDouble(c[5]), Double.parseDouble(c[6]));
    }

    /** @return the next line the predicate accepts, keeping the others for the error message; null at end */
    private String nextLine(java.util.function.Predicate<String> wanted) throws IOException {
        for (String l; (l = fromDriver.readLine()) != null; ) {
            if (wanted.test(l)) {
                return l;
            }
            other.add(l);
        }
        return null;
    }

    private IllegalStateException failed() {
        String err;
        try {
            proc.waitFor();
            err = String.join(" | ", Files.readAllLines(errFile));
        } catch (IOException | InterruptedException e) {
            err = e.toString();
        }
        return new IllegalStateException("the swipl benchmark driver failed (exit "
                + (proc.isAlive() ? "-" : Integer.toString(proc.exitValue())) + "): " + err
                + (other.isEmpty() ? "" : " | " + String.join(" | ", other)));
    }

    /** Ends the driver: end of file on its standard input; it must exit 0. */
    @Override
    public void close() {
        try {
            toDriver.close();
            int code = proc.waitFor();
            Files.deleteIfExists(errFile);
            if (code != 0) {
                throw new IllegalStateException("the swipl benchmark driver exited " + code);
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            proc.destroy();
        } finally {
            if (proc.isAlive()) {
                proc.destroy();
            }
        }
    }
}
