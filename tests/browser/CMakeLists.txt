# Headless chromium checks of report.html and index.html (issue 16).
