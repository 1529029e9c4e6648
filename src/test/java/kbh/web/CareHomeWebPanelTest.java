package kbh.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.util.List;
import kbh.server.TestServer;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.openqa.selenium.WebElement;
import org.openqa.selenium.support.ui.Select;
import org.openqa.selenium.support.ui.WebDriverWait;

/**
 * The web panel of a setting that is only a folder (the care home): its form offers the folder's services, a
 * carer's request is taken and planned, and a resident's request for a neighbour gets the access policy's
 * sentence beside the form, in a real headless Chromium.
 */
class CareHomeWebPanelTest {
    private static TestServer server;
    private static PanelBrowser panel;
    private static WebDriverWait wait;

    @BeforeAll
    static void start() throws Exception {
        server = new TestServer(Files.createTempDirectory("kbh-care-web"), "--speed", "8", "--world", "carehome");
        String manager = server.manager();
        server.addAndLogin(manager, "c01", "carer-secret-1");
        server.addAndLogin(manager, "r01", "resident-secret-1");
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

    @Test
    void aCarerOrdersAMealAndAResidentCannotOrderForANeighbour() {
        panel.logIn("c01", "carer-secret-1");
        wait.until(d -> id("setting-name").getText().contains("the care home"));
        wait.until(d -> new Select(id("rq-service")).getOptions().size() == 3);
        List<String> offered = new Select(id("rq-service")).getOptions().stream()
                .map(o -> o.getAttribute("value")).toList();
        // A carer may ask for all but medicine (service_execution_policy:category_may_request/2).
        assertEquals(List.of("deliverMeal", "escortResident", "deliverObject"), offered);
        new Select(id("rq-service")).selectByValue("deliverMeal");
        panel.fill("rq-for", "r03");
        panel.fill("rq-from", "kitchen");
        panel.fill("rq-to", "room3");
        id("rq-submit").click();
        wait.until(d -> id("rq-done").getText().matches("request \\d+ accepted"));
        id("cmd-schedule").click();
        wait.until(d -> id("notice").isDisplayed() && id("notice").getText().contains("Service plan generated"));

        id("logout").click();
        wait.until(d -> id("login-view").isDisplayed());
        panel.logIn("r01", "resident-secret-1");
        wait.until(d -> !new Select(id("rq-service")).getOptions().isEmpty());
        new Select(id("rq-service")).selectByValue("deliverMeal");
        panel.fill("rq-for", "r02");
        panel.fill("rq-from", "kitchen");
        panel.fill("rq-to", "room2");
        id("rq-submit").click();
        wait.until(d -> id("rq-error").getText().contains("a resident may request services only for themselves"));
    }
}
