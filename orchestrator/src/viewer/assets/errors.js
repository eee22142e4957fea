// Records every JavaScript error and console.error into the <html> element's
// data-js-errors attribute (a JSON list), so that a headless browser's --dump-dom shows them.
(function () {
  "use strict";
  var errors = [];
  function record(message) {
    errors.push(String(message));
    document.documentElement.setAttribute("data-js-errors", JSON.stringify(errors));
  }
  document.documentElement.setAttribute("data-js-errors", "[]");
  window.addEventListener("error", function (event) {
    record(event.message + " (" + event.filename + ":" + event.lineno + ")");
  });
  window.addEventListener("unhandledrejection", function (event) {
    record("unhandled rejection: " + event.reason);
  });
  var consoleError = console.error;
  console.error = function () {
    record(Array.prototype.map.call(arguments, String).join(" "));
    consoleError.apply(console, arguments);
  };
})();
