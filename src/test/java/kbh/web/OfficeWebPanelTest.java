package kbh.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.util.List;
import kbh.server.TestServer;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.openqa.selenium.By;
import org.openqa.selenium.WebElement;
import org.openqa.selenium.support.ui.WebDriverWait;

/**
 * The office's web panel in a real headless Chromium at 1280x800, as the secretary uses it: the form asks for an
 * object and its receiver (no From or To, not even their labels), three deliveries are taken, and the plan shows
 * each step with the Policy-Base's why (the office's explain_plan speaks of receivers, not of requests).
 */
class OfficeWebPanelTest {
    private static TestServer server;
    private static PanelBrowser panel;
    private static WebDriverWait wait;

    @BeforeAll
    static void start() throws Exception {
        server = new TestServer(Files.createTempDirectory("kbh-office-web"), "--speed", "8", "--world", "office");
        server.addAndLogin(server.manager(), "secretary", "secretary-secret");
        panel = new PanelBrowser(server);
        wait = panel.wait;
    }

    @AfterAll
    static void stop() throws Exception {
        PanelBrowser.closeBoth(panel, server);
    }

    private static WebElement id(String id) {
        return panel.id(id);
    }

    /** Fills the office form and sends it; waits for the server's "accepted". */
    private static void deliver(String category, String receiver, boolean confidential, boolean urgent) {
        String last = id("rq-done").getText();
        panel.fill("rq-for", receiver);
        panel.fill("rq-category", category);
        for (var box : List.of(List.of("rq-confidential", confidential), List.of("rq-urgent", urgent))) {
            if (id((String) box.get(0)).isSelected() != (Boolean) box.get(1)) {
                id((String) box.get(0)).click();
            }
        }
        id("rq-submit").click();
        wait.until(d -> !id("rq-done").getText().equals(last) && id("rq-done").getText().matches("request \\d+ accepted"));
    }

    @Test
    void theSecretaryAsksForThreeDeliveriesAndThePlanSaysWhyForEach() throws Exception {
        panel.logIn("secretary", "secretary-secret");
        wait.until(d -> id("setting-name").getText().contains("office"));
        assertEquals(List.of(), panel.visible("label[for=rq-from], #rq-from, label[for=rq-to], #rq-to"),
                "the office form shows the hospital's From and To");
        // The office's form/1: the object's category, its receiver, then the flags; the service is the desk's one.
        wait.until(d -> !panel.visible("#rq-category").isEmpty());
        assertEquals(List.of("rq-category", "rq-for", "rq-confidential", "rq-urgent"),
                panel.visible("#rq-service, #rq-category, #rq-for, #rq-confidential, #rq-urgent"));

        deliver("Mail", "kim", false, false);
        deliver("Fax", "lee", false, true);
        deliver("Notes", "ali", true, false);
        id("cmd-schedule").click();
        // Each step of the plan: its request and the office's lines about that request's receiver.
        wait.until(d -> (Boolean) panel.js("const s = [...document.querySelectorAll('#plan li')];"
                + " return s.length === 3 && s.every((li) => li.querySelectorAll('.why').length > 0)"));
        @SuppressWarnings("unchecked")
        List<String> steps = (List<String>) panel.js("return [...document.querySelectorAll('#plan li')]"
                + ".map((li) => li.innerText)");
        System.out.println("[OfficeWebPanelTest] the office plan as shown:\n" + String.join("\n", steps));
        JsonNode why = server.get("/api/why", server.login("secretary", "secretary-secret")).body();
        for (JsonNode about : why.get("about")) {
            String step = steps.stream().filter(s -> s.startsWith("request " + about.get("request").asText() + " "))
                    .findFirst().orElse("");
            assertFalse(about.get("lines").isEmpty(), "the office says nothing about request " + about);
            for (JsonNode line : about.get("lines")) {
                assertTrue(step.contains(line.asText()), "the step of request " + about.get("request") + " does not"
                        + " show '" + line.asText() + "':\n" + step);
            }
        }
        assertEquals(3, why.get("about").size(), why.toString());

        // The badge says in words what the robot does (the office's loop runs from the start; rounds wait for Start).
        JsonNode robot = server.get("/api/robot", server.login("secretary", "secretary-secret")).body();
        String words = robot.get("state").asText().equals("IN_SERVICE")
                ? robot.get("service_started").asBoolean() ? "In service" : "Waiting for Start" : null;
        wait.until(d -> id("state").getText().equals(words));
        assertTrue(browser().findElements(By.cssSelector("#requests tbody tr")).size() >= 3);
        panel.screenshot("panel-office.png", "plan-card"); // the plan and its why, under the bar that stays on top
    }

    private static org.openqa.selenium.WebDriver browser() {
        return panel.browser;
    }
}
