// A small JSON reader for lightlab's own files (--explain-json's, read by
// lightlab-figures' diagrams and by the tests): objects, arrays, strings
// (with \" \\ \uXXXX below 0x80), numbers, true, false and null. Throws
// std::runtime_error on anything else, with where.
#pragma once

#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ll {

struct Json {
    enum Kind { Null, Bool, Number, String, Array, Object } kind = Null;
    bool boolean = false;
    double number = 0;
    std::string string;
    std::vector<Json> array;
    std::map<std::string, Json> object;

    bool has(const std::string &key) const { return kind == Object && object.count(key); }
    const Json &operator[](const std::string &key) const {
        auto it = object.find(key);
        if (kind != Object || it == object.end()) throw std::runtime_error("json: no key " + key);
        return it->second;
    }
    const Json &operator[](size_t i) const {
        if (kind != Array || i >= array.size()) throw std::runtime_error("json: no element " + std::to_string(i));
        return array[i];
    }
    size_t size() const { return kind == Array ? array.size() : object.size(); }
    double num(size_t i) const { return (*this)[i].number; }
};

class JsonReader {
public:
    explicit JsonReader(const std::string &text) : s_(text) {}
    Json read() {
        Json v = value();
        space();
        if (at_ != s_.size()) fail("text after the value");
        return v;
    }

private:
    const std::string &s_;
    size_t at_ = 0;

    [[noreturn]] void fail(const std::string &what) {
        throw std::runtime_error("json: " + what + " at byte " + std::to_string(at_));
    }
    void space() {
        while (at_ < s_.size() && (s_[at_] == ' ' || s_[at_] == '\n' || s_[at_] == '\t' || s_[at_] == '\r')) at_++;
    }
    bool take(char c) {
        space();
        if (at_ < s_.size() && s_[at_] == c) {
            at_++;
            return true;
        }
        return false;
    }
    void expect(char c) {
        if (!take(c)) fail(std::string("expected '") + c + "'");
    }
    std::string str() {
        expect('"');
        std::string out;
        while (at_ < s_.size() && s_[at_] != '"') {
            char c = s_[at_++];
            if (c == '\\') {
                if (at_ >= s_.size()) fail("a string's end");
                const char e = s_[at_++];
                if (e == 'u') {
                    if (at_ + 4 > s_.size()) fail("a \\u escape");
                    out += static_cast<char>(std::strtol(s_.substr(at_, 4).c_str(), nullptr, 16));
                    at_ += 4;
                } else {
                    out += e == 'n' ? '\n' : e == 't' ? '\t' : e;
                }
            } else {
                out += c;
            }
        }
        if (at_ >= s_.size()) fail("a string without its end");
        at_++;
        return out;
    }
    Json value() {
        space();
        if (at_ >= s_.size()) fail("no value");
        Json v;
        const char c = s_[at_];
        if (c == '{') {
            at_++;
            v.kind = Json::Object;
            if (take('}')) return v;
            do {
                space();
                const std::string key = str();
                expect(':');
                v.object[key] = value();
            } while (take(','));
            expect('}');
        } else if (c == '[') {
            at_++;
            v.kind = Json::Array;
            if (take(']')) return v;
            do v.array.push_back(value());
            while (take(','));
            expect(']');
        } else if (c == '"') {
            v.kind = Json::String;
            v.string = str();
        } else if (s_.compare(at_, 4, "true") == 0) {
            v.kind = Json::Bool, v.boolean = true, at_ += 4;
        } else if (s_.compare(at_, 5, "false") == 0) {
            v.kind = Json::Bool, at_ += 5;
        } else if (s_.compare(at_, 4, "null") == 0) {
            at_ += 4;
        } else {
            char *end = nullptr;
            v.kind = Json::Number;
            v.number = std::strtod(s_.c_str() + at_, &end);
            if (end == s_.c_str() + at_) fail("not a value");
            at_ = static_cast<size_t>(end - s_.c_str());
        }
        return v;
    }
};

inline Json parse_json(const std::string &text) { return JsonReader(text).read(); }

}  // namespace ll
