#pragma once
// The report page's style sheet and script, inlined into every page so that it
// needs no other file. The script only adds behaviour (viewer modes, swipe,
// toggle); without it the page still shows everything side by side.
namespace duo {

const char* report_css();
const char* report_js();

}  // namespace duo
