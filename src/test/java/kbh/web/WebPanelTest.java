package kbh.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.time.Duration;
import java.util.List;
import kbh.server.TestServer;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.openqa.selenium.By;
import org.openqa.selenium.Keys;
import org.openqa.selenium.StaleElementReferenceException;
import org.openqa.selenium.OutputType;
import org.openqa.selenium.WebDriver;
import org.openqa.selenium.WebElement;
import org.openqa.selenium.chrome.ChromeDriver;
import org.openqa.selenium.interactions.Actions;
import org.openqa.selenium.support.ui.Select;
import org.openqa.selenium.support.ui.WebDriverWait;

/**
 * The web HRI panel in a real browser: Debian's headless Chromium through its
 * chromedriver and Selenium, on a real kbh serve. A nurse logs in, asks for a
 * medicine delivery, starts the robot, sees its marker move, brakes, sees it
 * stand still, releases, and sees the request completed; a patient then finds
 * no other patient on the page.
 */
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class WebPanelTest {
    private static TestServer server;
    private static PanelBrowser panel;
    private static WebDriver browser;
    private static WebDriverWait wait;

    @BeforeAll
    static void start() throws Exception {
        server = new TestServer(Files.createTempDirectory("kbh-web-panel"), "--speed", "8");
        String manager = server.manager();
        String nurse = server.addAndLogin(manager, "n01", "nurse-secret-1");
        server.addAndLogin(manager, "p02", "patient-secret-2");
        // Another patient's request, which p02's panel must not show.
        assertEquals(201, server.post("/api/requests", nurse, "{\"service\":\"provideInfo\",\"for\":\"p03\","
                + "\"from\":\"femaleWard\",\"to\":\"vipCabin\"}").status());
        panel = new PanelBrowser(server);
        browser = panel.browser;
        wait = panel.wait;
    }

    @AfterAll
    static void stop() throws Exception {
        if (panel != null) {
            panel.close();
        }
        if (server != null) {
            server.close();
        }
    }

    private static WebElement id(String id) {
        return panel.id(id);
    }

    private static void logIn(String user, String secret) {
        panel.logIn(user, secret);
    }

    private static void fill(String field, String value) {
        panel.fill(field, value);
    }

    private static double[] robotAt() {
        WebElement r = id("robot");
        String x = r.getAttribute("data-x");
        String y = r.getAttribute("data-y");
        return x == null || x.isEmpty() ? null : new double[] {Double.parseDouble(x), Double.parseDouble(y)};
    }

    private static int requestsOnRecord() throws Exception {
        return server.get("/api/requests", server.manager()).body().size();
    }

    @Test
    @Order(1)
    void aNurseRequestsMedicineWatchesTheRobotBrakesReleasesAndSeesItCompleted() throws Exception {
        logIn("n01", "nurse-secret-1");
        new Select(id("rq-service")).selectByValue("deliverMedicine");
        fill("rq-for", "p02");
        fill("rq-from", "nursesRoom");

        // Bad input: the server's sentence beside the form, and never two requests.
        int before = requestsOnRecord();
        fill("rq-to", "femalWard");
        new Actions(browser).doubleClick(id("rq-submit")).perform();
        wait.until(d -> id("rq-error").getText().contains("femalWard"));
        id("rq-to").clear();
        id("rq-submit").click();
        wait.until(d -> id("rq-error").getText().contains("the request has no 'to'"));
        assertEquals(before, requestsOnRecord(), "a refused form left a request");

        fill("rq-to", "femaleWard");
        new Actions(browser).doubleClick(id("rq-submit")).perform();
        wait.until(d -> id("rq-done").getText().matches("request \\d+ accepted"));
        long mine = Long.parseLong(id("rq-done").getText().replaceAll("\\D", ""));
        Thread.sleep(500);
        assertEquals(before + 1, requestsOnRecord(), "a double click made other than one request");
        wait.until(d -> !browser.findElements(By.cssSelector("#requests tr[data-id='" + mine + "']")).isEmpty());
        id("cmd-schedule").click();
        wait.until(d -> id("notice").isDisplayed() && id("notice").getText().contains("Service plan generated"));
        wait.until(d -> !browser.findElements(By.cssSelector("#plan li")).isEmpty());
        // The lists are drawn anew on every refresh: read them inside waits (which retry), or in one script call.
        wait.until(d -> !d.findElement(By.cssSelector("#plan li .why")).getText().isBlank());

        wait.until(d -> robotAt() != null);
        long poses = Long.parseLong(id("robot").getAttribute("data-poses"));
        Thread.sleep(1000);
        long perSecond = Long.parseLong(id("robot").getAttribute("data-poses")) - poses;
        assertTrue(perSecond >= 5, "the map moved " + perSecond + " times in a second, not 5 or more");
        double[] at = robotAt();
        id("cmd-start").click();
        wait.until(d -> {
            double[] now = robotAt();
            return Math.hypot(now[0] - at[0], now[1] - at[1]) > 0.5;
        });
        wait.until(d -> !id("route").getAttribute("points").isBlank());
        Files.copy(((ChromeDriver) browser).getScreenshotAs(OutputType.FILE).toPath(), Path.of("target",
                "web-panel.png"), StandardCopyOption.REPLACE_EXISTING);

        // The keyboard brakes (Escape), from anywhere on the page.
        id("events-title").click();
        new Actions(browser).sendKeys(Keys.ESCAPE).perform();
        wait.until(d -> id("state").getText().equals("Braked"));
        Thread.sleep(300); // the pose in flight when the brake came
        double[] braked = robotAt();
        Thread.sleep(1500);
        double[] still = robotAt();
        assertTrue(Math.hypot(still[0] - braked[0], still[1] - braked[1]) < 0.02,
                "the robot moved while braked: " + List.of(braked[0], braked[1]) + " -> " + List.of(still[0], still[1]));

        id("release").click();
        wait.until(d -> id("state").getText().equals("InService"));
        new WebDriverWait(browser, Duration.ofSeconds(120)).ignoring(StaleElementReferenceException.class)
                .until(d -> "completed".equals(
                browser.findElement(By.cssSelector("#requests tr[data-id='" + mine + "']")).getAttribute("data-state")));
        assertTrue(browser.findElements(By.cssSelector("#events li")).size() > 3, "no events in the log");
    }

    @Test
    @Order(2)
    void aPatientFindsNoOtherPatientOnThePage() throws Exception {
        String nurse = server.login("n01", "nurse-secret-1");
        long byNurse = server.post("/api/requests", nurse, "{\"service\":\"deliverMedicine\",\"for\":\"p02\","
                + "\"from\":\"nursesRoom\",\"to\":\"femaleWard\"}").body().get("id").asLong();
        long own = server.post("/api/requests", server.login("p02", "patient-secret-2"), "{\"service\":\"provideInfo\","
                + "\"for\":\"p02\",\"from\":\"femaleWard\",\"to\":\"maleWard\"}").body().get("id").asLong();
        id("logout").click();
        wait.until(d -> id("login-view").isDisplayed());
        logIn("p02", "patient-secret-2");
        wait.until(d -> !browser.findElements(By.cssSelector("#requests tbody tr")).isEmpty());
        @SuppressWarnings("unchecked")
        List<List<String>> rows = (List<List<String>>) ((ChromeDriver) browser).executeScript(
                "return [...document.querySelectorAll('#requests tbody tr')]"
                + ".map(tr => [...tr.cells].map(td => td.textContent));");
        assertFalse(rows.isEmpty());
        for (List<String> cells : rows) {
            assertTrue(cells.get(2).equals("p02") || cells.get(3).equals("p02"), "p02 sees another patient's request: "
                    + cells);
        }
        // Cancel only where the Policy-Base lets p02: their own request, not the nurse's for them.
        wait.until(d -> !browser.findElements(By.cssSelector("#requests tr[data-id='" + own + "'] button")).isEmpty());
        assertFalse(browser.findElements(By.cssSelector("#requests tr[data-id='" + byNurse + "']")).isEmpty(),
                "p02 does not see the nurse's request for them");
        assertTrue(browser.findElements(By.cssSelector("#requests tr[data-id='" + byNurse + "'] button")).isEmpty(),
                "p02 is offered to cancel the nurse's request");
        String page = id("panel-view").getText();
        for (String other : List.of("p01", "p03", "p04", "p05", "C. Lee")) {
            assertFalse(page.contains(other), "p02's page names " + other + ":\n" + page);
        }
        assertTrue(id("plan-none").getText().contains("may not see the plan"), id("plan-none").getText());
    }

    @Test
    @Order(3)
    void onAPhoneTheBrakeIsThereAndNothingSpillsSideways() throws Exception {
        browser.manage().window().setSize(new org.openqa.selenium.Dimension(390, 844));
        wait.until(d -> id("brake").isDisplayed());
        long width = (Long) ((ChromeDriver) browser).executeScript("return document.documentElement.scrollWidth");
        long view = (Long) ((ChromeDriver) browser).executeScript("return window.innerWidth");
        assertTrue(width <= view, "the page is " + width + " px wide on a " + view + " px screen");
        WebElement brake = id("brake");
        assertTrue(brake.getRect().getX() >= 0 && brake.getRect().getX() + brake.getRect().getWidth() <= view,
                "the brake is off the screen: " + brake.getRect());
        Files.copy(((ChromeDriver) browser).getScreenshotAs(OutputType.FILE).toPath(), Path.of("target",
                "web-panel-phone.png"), StandardCopyOption.REPLACE_EXISTING);
    }
}
