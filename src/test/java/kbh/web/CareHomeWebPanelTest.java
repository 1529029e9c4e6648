package kbh.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import kbh.server.TestServer;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.openqa.selenium.By;
import org.openqa.selenium.StaleElementReferenceException;
import org.openqa.selenium.WebDriver;
import org.openqa.selenium.WebElement;
import org.openqa.selenium.chrome.ChromeDriver;
import org.openqa.selenium.chrome.ChromeDriverService;
import org.openqa.selenium.chrome.ChromeOptions;
import org.openqa.selenium.support.ui.Select;
import org.openqa.selenium.support.ui.WebDriverWait;

/**
 * The web panel of a setting that is only a folder (the care home): its form offers the folder's services, a
 * carer's request is taken and planned, and a resident's request for a neighbour gets the access policy's
 * sentence beside the form, in a real headless Chromium.
 */
class CareHomeWebPanelTest {
    private static final Path CHROMIUM = Path.of("/usr/bin/chromium");
    private static final Path DRIVER = Path.of("/usr/bin/chromedriver");

    private static TestServer server;
    private static WebDriver browser;
    private static WebDriverWait wait;

    @BeforeAll
    static void start() throws Exception {
        assertTrue(Files.isExecutable(CHROMIUM) && Files.isExecutable(DRIVER), "the web panel's test needs Debian's"
                + " chromium and chromium-driver: apt-get install chromium chromium-driver (./kbh test does)");
        server = new TestServer(Files.createTempDirectory("kbh-care-web"), "--speed", "8", "--world", "carehome");
        String manager = server.manager();
        server.addAndLogin(manager, "c01", "carer-secret-1");
        server.addAndLogin(manager, "r01", "resident-secret-1");
        ChromeOptions options = new ChromeOptions();
        options.setBinary(CHROMIUM.toFile());
        options.addArguments("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--window-size=1280,800");
        ChromeDriverService service = new ChromeDriverService.Builder().usingDriverExecutable(DRIVER.toFile())
                .usingAnyFreePort().build();
        browser = new ChromeDriver(service, options);
        wait = new WebDriverWait(browser, Duration.ofSeconds(60));
        wait.ignoring(StaleElementReferenceException.class);
    }

    @AfterAll
    static void stop() throws Exception {
        if (browser != null) {
            browser.quit();
        }
        if (server != null) {
            server.close();
        }
    }

    private static WebElement id(String id) {
        return browser.findElement(By.id(id));
    }

    private static void logIn(String user, String secret) {
        browser.get(server.uri("/").toString());
        wait.until(d -> id("login-user").isDisplayed());
        id("login-user").clear();
        id("login-user").sendKeys(user);
        id("login-secret").sendKeys(secret);
        id("login-submit").click();
        wait.until(d -> id("panel-view").isDisplayed() && id("who").getText().startsWith(user));
    }

    private static void fill(String field, String value) {
        WebElement e = id(field);
        e.clear();
        e.sendKeys(value);
    }

    @Test
    void aCarerOrdersAMealAndAResidentCannotOrderForANeighbour() {
        logIn("c01", "carer-secret-1");
        wait.until(d -> id("setting-name").getText().contains("carehome"));
        wait.until(d -> new Select(id("rq-service")).getOptions().size() == 3);
        List<String> offered = new Select(id("rq-service")).getOptions().stream()
                .map(o -> o.getAttribute("value")).toList();
        // A carer may ask for all but medicine (service_execution_policy:category_may_request/2).
        assertEquals(List.of("deliverMeal", "escortResident", "deliverObject"), offered);
        new Select(id("rq-service")).selectByValue("deliverMeal");
        fill("rq-for", "r03");
        fill("rq-from", "kitchen");
        fill("rq-to", "room3");
        id("rq-submit").click();
        wait.until(d -> id("rq-done").getText().matches("request \\d+ accepted"));
        id("cmd-schedule").click();
        wait.until(d -> id("notice").isDisplayed() && id("notice").getText().contains("Service plan generated"));

        id("logout").click();
        wait.until(d -> id("login-view").isDisplayed());
        logIn("r01", "resident-secret-1");
        wait.until(d -> !new Select(id("rq-service")).getOptions().isEmpty());
        new Select(id("rq-service")).selectByValue("deliverMeal");
        fill("rq-for", "r02");
        fill("rq-from", "kitchen");
        fill("rq-to", "room2");
        id("rq-submit").click();
        wait.until(d -> id("rq-error").getText().contains("a resident may request services only for themselves"));
    }
}
