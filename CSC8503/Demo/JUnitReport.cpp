#include "JUnitReport.h"

#include "TextEscape.h"

#include <pugixml.hpp>

#include <cstdio>
#include <filesystem>
#include <sstream>

using namespace NCL::CSC8503;

namespace {
    std::string Seconds(double s) {
        char text[32];
        std::snprintf(text, sizeof text, "%.6f", s);
        return text;
    }

    std::string Stem(const std::string& file) { return std::filesystem::path(file).stem().string(); }

    // Every string placed in the document: only characters XML 1.0 allows, valid UTF-8 whatever the input.
    std::string Xml(const std::string& text) { return XmlText(text); }
}

std::string NCL::CSC8503::JUnitXml(const RunRecord& run, const std::string& outDir, const std::string& hostname) {
    pugi::xml_document doc;
    pugi::xml_node decl = doc.append_child(pugi::node_declaration);
    decl.append_attribute("version") = "1.0";
    decl.append_attribute("encoding") = "UTF-8";

    const std::string tests = std::to_string(run.expectations.size());
    const std::string failures = std::to_string(run.Failed());
    const std::string suiteName = Xml(std::filesystem::path(run.scriptFile).filename().string());

    pugi::xml_node suites = doc.append_child("testsuites");
    suites.append_attribute("name") = "csc8503-demo";
    suites.append_attribute("tests") = tests.c_str();
    suites.append_attribute("failures") = failures.c_str();
    suites.append_attribute("errors") = "0";
    suites.append_attribute("time") = Seconds(run.seconds).c_str();

    pugi::xml_node suite = suites.append_child("testsuite");
    suite.append_attribute("name") = suiteName.c_str();
    suite.append_attribute("tests") = tests.c_str();
    suite.append_attribute("failures") = failures.c_str();
    suite.append_attribute("errors") = "0";
    suite.append_attribute("skipped") = "0";
    suite.append_attribute("time") = Seconds(run.seconds).c_str();
    suite.append_attribute("timestamp") = run.timestamp.substr(0, 19).c_str();  // the schema's form: no zone
    suite.append_attribute("hostname") = Xml(hostname).c_str();

    pugi::xml_node properties = suite.append_child("properties");
    auto property = [&](const char* name, const std::string& value) {
        pugi::xml_node p = properties.append_child("property");
        p.append_attribute("name") = name;
        p.append_attribute("value") = Xml(value).c_str();
    };
    property("script", run.scriptFile);
    property("backend", run.backend);
    property("window", std::to_string(run.width) + "x" + std::to_string(run.height));
    property("msaa", std::to_string(run.msaa));
    if (!run.msaaNote.empty()) property("msaa-note", run.msaaNote);
    property("frames", std::to_string(run.frames));
    property("rays", std::to_string(run.rays.size()));

    const std::string classname = Xml(Stem(run.scriptFile));
    for (const RecordedExpectation& e : run.expectations) {
        const std::string name = suiteName + ":" + std::to_string(e.line) + ": " + Xml(e.text);
        pugi::xml_node testcase = suite.append_child("testcase");
        testcase.append_attribute("name") = name.c_str();
        testcase.append_attribute("classname") = classname.c_str();
        testcase.append_attribute("time") = Seconds(e.seconds).c_str();
        if (e.passed) continue;
        pugi::xml_node failure = testcase.append_child("failure");
        failure.append_attribute("message") = Xml(e.why).c_str();
        failure.append_attribute("type") = "expect";
        std::ostringstream body;
        body << run.scriptFile << ":" << e.line << ":" << e.column << ": expectation failed in frame " << e.frame
             << ": " << e.why;
        failure.text().set(Xml(body.str()).c_str());
        if (!e.pictures.empty()) {
            std::string attachments;
            for (const std::string& picture : e.pictures) {
                attachments += "[[ATTACHMENT|" + (std::filesystem::path(outDir) / picture).string() + "]]\n";
            }
            testcase.append_child("system-out").text().set(Xml(attachments).c_str());
        }
    }
    std::ostringstream text;
    doc.save(text, "  ", pugi::format_default, pugi::encoding_utf8);
    return text.str();
}
