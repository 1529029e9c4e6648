package kbh.web;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import kbh.server.TestServer;
import org.openqa.selenium.By;
import org.openqa.selenium.StaleElementReferenceException;
import org.openqa.selenium.WebDriver;
import org.openqa.selenium.WebElement;
import org.openqa.selenium.chrome.ChromeDriver;
import org.openqa.selenium.chrome.ChromeDriverService;
import org.openqa.selenium.chrome.ChromeOptions;
import org.openqa.selenium.support.ui.WebDriverWait;

/** A real headless Chromium on a test server's web panel, and what a person does there: log in, fill a field. */
final class PanelBrowser implements AutoCloseable {
    private static final Path CHROMIUM = Path.of("/usr/bin/chromium");
    private static final Path DRIVER = Path.of("/usr/bin/chromedriver");

    final WebDriver browser;
    final WebDriverWait wait;
    private final TestServer server;

    PanelBrowser(TestServer server) {
        assertTrue(Files.isExecutable(CHROMIUM) && Files.isExecutable(DRIVER), "the web panel's test needs Debian's"
                + " chromium and chromium-driver: apt-get install chromium chromium-driver (./kbh test does)");
        this.server = server;
        ChromeOptions options = new ChromeOptions();
        options.setBinary(CHROMIUM.toFile());
        options.addArguments("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--window-size=1280,800");
        ChromeDriverService service = new ChromeDriverService.Builder().usingDriverExecutable(DRIVER.toFile())
                .usingAnyFreePort().build();
        browser = new ChromeDriver(service, options);
        wait = new WebDriverWait(browser, Duration.ofSeconds(60));
        wait.ignoring(StaleElementReferenceException.class); // the tables are drawn anew as the robot works
    }

    WebElement id(String id) {
        return browser.findElement(By.id(id));
    }

    void logIn(String user, String secret) {
        browser.get(server.uri("/").toString());
        wait.until(d -> id("login-user").isDisplayed());
        id("login-user").clear();
        id("login-user").sendKeys(user);
        id("login-secret").sendKeys(secret);
        id("login-submit").click();
        wait.until(d -> id("panel-view").isDisplayed() && id("who").getText().startsWith(user));
    }

    void fill(String field, String value) {
        WebElement e = id(field);
        e.clear();
        e.sendKeys(value);
    }

    @Override
    public void close() {
        browser.quit();
    }
}
