package kbh.planner;

import org.jpl7.JPL;
import org.jpl7.Query;

/** The Prolog side of {@code kbh doctor}: checks that JPL and SWI-Prolog's native packages work together. */
public final class PrologDiagnostics {
    private PrologDiagnostics() {
    }

    /**
     * @return "jpl.jar 7.6.1 matches /usr/lib/.../libjpl.so"
     * @throws IllegalStateException when jpl.jar and libjpl.so are of different versions
     */
    public static String jplVersions() {
        String javaSide = JPL.version_string();
        String cSide = PrologEngine.get().call(() -> new Query("jpl:jpl_c_lib_version(V)").oneSolution().get("V").name());
        if (!javaSide.equals(cSide)) {
            throw new IllegalStateException("jpl.jar is " + javaSide + " but libjpl.so is " + cSide);
        }
        String lib = PrologEngine.get().call(() -> new Query(
                "absolute_file_name(foreign(libjpl), F, [file_type(executable), access(read)])")
                .oneSolution().get("F").name());
        return "jpl.jar " + javaSide + " matches " + lib;
    }

    /**
     * @return a line saying library(time) loads and stops a looping goal
     * @throws IllegalStateException when call_with_time_limit/2 does not work
     */
    public static String timeLibrary() {
        boolean ok = PrologEngine.get().call(() -> new Query(
                "use_module(library(time)), catch(call_with_time_limit(0.05, (repeat, fail)), time_limit_exceeded, true)")
                .hasSolution());
        if (!ok) {
            throw new IllegalStateException("call_with_time_limit/2 did not work");
        }
        return "loads; call_with_time_limit/2 stops a looping goal";
    }
}
