// junit.xml read by a real XML parser (libxml2) and validated against the common JUnit schema
// (tests/support/junit.xsd), for the tests of validation/junit and of `tramp validate` / `tramp merge`.
#pragma once

#include <libxml/parser.h>
#include <libxml/xmlschemas.h>
#include <libxml/xpath.h>

#include <cstdarg>
#include <cstdio>
#include <memory>
#include <string>

#ifndef TRAMP_SOURCE_DIR
#error "TRAMP_SOURCE_DIR must name the source folder"
#endif

namespace tramp::test {

class JunitDocument {
public:
    // Parses `text` strictly (no recovery, no network); error() says what failed, empty when fine.
    explicit JunitDocument(const std::string& text) {
        xmlSetGenericErrorFunc(&error_, &JunitDocument::collect);
        doc_.reset(xmlReadMemory(text.data(), static_cast<int>(text.size()), "junit.xml", nullptr, XML_PARSE_NONET));
        if (!doc_) {
            if (error_.empty()) error_ = "not well-formed";
            return;
        }
        const std::string xsd = std::string(TRAMP_SOURCE_DIR) + "/tests/support/junit.xsd";
        std::unique_ptr<xmlSchemaParserCtxt, decltype(&xmlSchemaFreeParserCtxt)> parser(
            xmlSchemaNewParserCtxt(xsd.c_str()), xmlSchemaFreeParserCtxt);
        std::unique_ptr<xmlSchema, decltype(&xmlSchemaFree)> schema(xmlSchemaParse(parser.get()), xmlSchemaFree);
        if (!schema) {
            error_ = "cannot read the schema " + xsd + ": " + error_;
            return;
        }
        std::unique_ptr<xmlSchemaValidCtxt, decltype(&xmlSchemaFreeValidCtxt)> validator(
            xmlSchemaNewValidCtxt(schema.get()), xmlSchemaFreeValidCtxt);
        xmlSchemaSetValidErrors(validator.get(), &JunitDocument::collect, &JunitDocument::collect, &error_);
        if (xmlSchemaValidateDoc(validator.get(), doc_.get()) != 0 && error_.empty()) error_ = "not valid";
    }
    ~JunitDocument() { xmlSetGenericErrorFunc(nullptr, nullptr); }
    JunitDocument(const JunitDocument&) = delete;
    JunitDocument& operator=(const JunitDocument&) = delete;

    const std::string& error() const { return error_; }
    bool ok() const { return error_.empty(); }

    // An XPath number, e.g. count(//testcase) or sum(//testsuite/@failures).
    double number(const std::string& xpath) const {
        if (!doc_) return -1;
        std::unique_ptr<xmlXPathContext, decltype(&xmlXPathFreeContext)> context(xmlXPathNewContext(doc_.get()),
                                                                                 xmlXPathFreeContext);
        std::unique_ptr<xmlXPathObject, decltype(&xmlXPathFreeObject)> result(
            xmlXPathEvalExpression(reinterpret_cast<const xmlChar*>(xpath.c_str()), context.get()), xmlXPathFreeObject);
        return result ? xmlXPathCastToNumber(result.get()) : -1;
    }
    // An XPath string, e.g. string(//testcase[1]/failure/@message).
    std::string text(const std::string& xpath) const {
        if (!doc_) return {};
        std::unique_ptr<xmlXPathContext, decltype(&xmlXPathFreeContext)> context(xmlXPathNewContext(doc_.get()),
                                                                                 xmlXPathFreeContext);
        std::unique_ptr<xmlXPathObject, decltype(&xmlXPathFreeObject)> result(
            xmlXPathEvalExpression(reinterpret_cast<const xmlChar*>(xpath.c_str()), context.get()), xmlXPathFreeObject);
        if (!result) return {};
        xmlChar* s = xmlXPathCastToString(result.get());
        std::string out = s ? reinterpret_cast<const char*>(s) : "";
        xmlFree(s);
        return out;
    }

private:
    static void collect(void* context, const char* format, ...) {
        // libxml2 reports in printf pieces; the format is enough to say what went wrong, and the
        // pieces' arguments are formatted too so the message names the element.
        va_list args;
        va_start(args, format);
        char buffer[512];
        std::vsnprintf(buffer, sizeof buffer, format, args);
        va_end(args);
        *static_cast<std::string*>(context) += buffer;
    }

    std::unique_ptr<xmlDoc, decltype(&xmlFreeDoc)> doc_{nullptr, xmlFreeDoc};
    std::string error_;
};

}  // namespace tramp::test
