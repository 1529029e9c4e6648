package kbh.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.util.List;
import kbh.server.TestServer;
import kbh.util.KbhHome;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.openqa.selenium.By;
import org.openqa.selenium.WebElement;

/**
 * The web panel of a fleet (kbh serve on hospital-fleet.world) in a real headless Chromium: the map draws both
 * robots, each under its name; the requests table says which robot holds each request; the robots card gives each
 * robot a brake of its own, which brakes that robot alone, and the fleet hands its request to the other robot.
 */
class FleetWebPanelTest {
    private static TestServer server;
    private static PanelBrowser panel;
    private static long info;

    @BeforeAll
    static void start() throws Exception {
        server = new TestServer(Files.createTempDirectory("kbh-fleet-panel"), "--world",
                KbhHome.worlds().resolve("hospital-fleet.world").toString(), "--kind", "hospital", "--speed", "1");
        String manager = server.manager();
        String nurse = server.addAndLogin(manager, "n01", "nurse-secret-1");
        assertEquals(201, server.post("/api/requests", nurse, "{\"service\":\"deliverMedicine\",\"for\":\"p02\","
                + "\"from\":\"nursesRoom\",\"to\":\"femaleWard\"}").status());
        TestServer.Reply i = server.post("/api/requests", nurse, "{\"service\":\"provideInfo\",\"for\":\"p02\","
                + "\"from\":\"femaleWard\",\"to\":\"maleWard\"}");
        assertEquals(201, i.status(), i.raw());
        assertEquals("r2", i.body().path("robot").asText(), "the fleet policy sends it to r2 (nearer): " + i.raw());
        info = i.body().get("id").asLong();
        panel = new PanelBrowser(server);
    }

    @AfterAll
    static void stop() throws Exception {
        PanelBrowser.closeBoth(panel, server);
    }

    private static String robotCell(long id) {
        List<WebElement> cells = panel.browser.findElements(By.cssSelector("#requests tr[data-id='" + id + "'] td"));
        return cells.size() < 7 ? null : cells.get(6).getText();
    }

    @Test
    void theMapShowsBothRobotsByNameAndEachHasABrakeOfItsOwn() throws Exception {
        panel.logIn("n01", "nurse-secret-1");
        // Both robots on the map, each named beside its marker; the lone robot's marker is not shown.
        panel.wait.until(d -> panel.visible("#fleet g.robot").size() == 2);
        assertEquals(List.of("r1", "r2"), panel.js("return [...document.querySelectorAll('#fleet g.robot')]"
                + ".map((g) => g.dataset.robot)"));
        assertEquals(List.of("r1", "r2"), panel.js("return [...document.querySelectorAll('#fleet g.robot text')]"
                + ".map((t) => t.textContent.split(' ')[0])"));
        assertTrue(panel.visible("#robot").isEmpty(), "the lone robot's marker shows on a fleet's map");
        // The robots card: each robot with its own brake; the table's robot column.
        panel.wait.until(d -> panel.visible("#robots li").size() == 2);
        panel.wait.until(d -> "r2".equals(robotCell(info)));
        assertTrue(panel.id("col-robot").isDisplayed(), "no Robot column");

        panel.browser.findElement(By.cssSelector("#robots [data-key='brake-r2']")).click();
        panel.wait.until(d -> panel.id("robots-said").getText().equals("r2: braked"));
        panel.wait.until(d -> "BRAKED".equals(panel.browser.findElement(By.cssSelector("#robots li[data-robot='r2']"))
                .getAttribute("data-state")));
        assertTrue(!"BRAKED".equals(panel.browser.findElement(By.cssSelector("#robots li[data-robot='r1']"))
                .getAttribute("data-state")), "r1 braked with r2");
        // The fleet hands r2's request to r1; the map's r2 says it is braked.
        panel.wait.until(d -> {
            panel.js("return refresh()");
            return "r1".equals(robotCell(info));
        });
        panel.wait.until(d -> ((String) panel.js("return document.querySelector(\"#fleet g.robot[data-robot='r2']"
                + " text\").textContent")).contains("braked"));
        // The header's state speaks for the fleet: not braked while r1 is not.
        assertTrue(!panel.id("state").getText().equals("Braked"), panel.id("state").getText());
        panel.screenshot("panel-fleet.png");
    }
}
