/** @file Reading a results report (index.html) back in tests: the page as written, or
the DOM a browser dumped after running its script. **/
#pragma once

#include <string>
#include <vector>

#include "core/json_io.h"

namespace polywear::test {

/** The page without the contents of its <script> elements (the chart library holds
markup-like strings that are not part of the page). **/
std::string stripScripts(const std::string& html);

/** &amp; &lt; &gt; &quot; &#39; and &#NN; decoded. **/
std::string htmlUnescape(const std::string& text);

/** The opening tags (text between '<' and '>') that carry attribute `name`. **/
std::vector<std::string> tagsWith(const std::string& dom, const std::string& name);

/** The value of attribute `name` in an opening tag's text, decoded; "" when absent. **/
std::string attributeOf(const std::string& tag, const std::string& name);

/** The text up to the next '<' after the opening tag that carries `marker` (e.g.
`id="status"`), decoded. **/
std::string textAfter(const std::string& dom, const std::string& marker);

/** A value the page shows from summary.json: its JSON pointer there, the run it belongs
to (comparison pages) and the text shown. **/
struct ShownValue {
  std::string path;
  std::string run;
  std::string text;
};
std::vector<ShownValue> shownSummaryValues(const std::string& dom);

/** "" when `shown` is what summary.json holds at its path (numbers to the 4 significant
digits the page shows), else what differs. **/
std::string compareWithSummary(const Json& summary, const ShownValue& shown);

/** The chart specifications of a page (the JSON of <script id="polywear-charts">). **/
Json chartSpecs(const std::string& html);

}  // namespace polywear::test
