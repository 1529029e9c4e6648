package kbh.architecture;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.library.Architectures;
import java.util.ArrayList;
import java.util.List;
import kbh.planner.KBPlanner;
import org.jpl7.Term;
import org.junit.jupiter.api.Test;

/**
 * The architecture of the thesis, checked on the compiled classes: Prolog
 * only in the KB Planner, and no package uses one above it (Fig. 4.1-1's
 * deliberative, reactive-executive and controller layers, top to bottom).
 */
class ArchitectureTest {
    /** Top to bottom; a package may use only the ones after it (the HRI and scenario runner are one layer). */
    private static final String[][] LAYERS = {
        {"CLI", "kbh.cli.."},
        {"Server", "kbh.server.."},
        {"HRI and scenarios", "kbh.hri..", "kbh.scenario.."},
        {"Benchmarks", "kbh.bench.."},
        {"Fleet", "kbh.fleet.."},
        {"Settings", "kbh.setting.."},
        {"Executive Supervisor", "kbh.supervisor.."},
        {"Service Coordinator", "kbh.service.."},
        {"Memory Manager", "kbh.memory.."},
        {"KB Planner", "kbh.planner.."},
        {"Controller", "kbh.controller.."},
        {"Simulator", "kbh.sim.."},
        {"World", "kbh.world.."},
        {"Utilities", "kbh.util.."},
    };

    private static final JavaClasses MAIN = new ClassFileImporter()
            .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS).importPackages("kbh");

    @Test
    void onlyTheKbPlannerTalksToProlog() {
        noClasses().that().resideOutsideOfPackage("kbh.planner..").should().dependOnClassesThat()
                .resideInAPackage("org.jpl7..")
                .because("JPL types stay in the KB Planner; domain records carry none").check(MAIN);
    }

    @Test
    void noGoalTextIsAskedOutsideTheKbPlanner() {
        noClasses().that().resideOutsideOfPackage("kbh.planner..").should()
                .callMethod(KBPlanner.class, "once", String.class, Term[].class)
                .orShould().callMethod(KBPlanner.class, "holds", String.class, Term[].class)
                .orShould().callMethod(KBPlanner.class, "replaceFacts", String.class, String.class, int.class, List.class)
                .because("every Prolog question is a typed method of kbh.planner").check(MAIN);
    }

    /** The classes whose code runs on the robot controller thread, the one that steps the world (nested ones too). */
    private static final String ROBOT_THREAD = "kbh\\.(supervisor\\.(RobotControllerThread|ServiceLoop|BehaviorCoordinator"
            + "|DriveBaseCommand|DriveCommand|StandCommand|AnswerCommand|Planning|Arrivals)|service\\.ServiceCoordinator"
            + "|controller\\.(Controller|Leg))(\\$.*)?";

    @Test
    void theRobotControllerThreadJoinsNoOtherThread() {
        noClasses().that().haveNameMatching(ROBOT_THREAD)
                .should().callMethod(Thread.class, "join")
                .orShould().callMethod(java.util.concurrent.CompletableFuture.class, "join")
                .orShould().callMethod(java.util.concurrent.CompletableFuture.class, "get")
                .orShould().callMethod(java.util.concurrent.Future.class, "get")
                .because("a policy question is posted to the planner thread and its answer picked up on a later"
                        + " tick (AnswerCommand)").check(MAIN);
    }

    @Test
    void noPackageUsesOneAboveIt() {
        Architectures.LayeredArchitecture arch = Architectures.layeredArchitecture().consideringOnlyDependenciesInLayers();
        for (String[] layer : LAYERS) {
            arch = arch.layer(layer[0]).definedBy(java.util.Arrays.copyOfRange(layer, 1, layer.length));
        }
        for (int i = 0; i < LAYERS.length; i++) {
            List<String> above = new ArrayList<>();
            for (int j = 0; j < i; j++) {
                above.add(LAYERS[j][0]);
            }
            arch = i == 0 ? arch.whereLayer(LAYERS[i][0]).mayNotBeAccessedByAnyLayer()
                    : arch.whereLayer(LAYERS[i][0]).mayOnlyBeAccessedByLayers(above.toArray(new String[0]));
        }
        arch.check(MAIN);
    }
}
