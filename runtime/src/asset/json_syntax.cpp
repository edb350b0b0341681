#include "asset/json_syntax.hpp"

#include <charconv>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <vector>

namespace meko::detail {
namespace {

// The problem found, with the byte offset where it was found.
struct SyntaxError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

bool is_digit(char c)
{
    return c >= '0' && c <= '9';
}

int hex_value(char c)
{
    if (is_digit(c)) return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

void append_utf8(std::string& out, std::uint32_t cp)
{
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

// A recursive-descent pass over the text that keeps only the keys of the open objects.
class SyntaxChecker {
public:
    explicit SyntaxChecker(std::string_view text) : mText(text) {}

    // Throws SyntaxError naming the first problem.
    void check_object_document()
    {
        if (mText.substr(0, 3) == "\xEF\xBB\xBF") mAt = 3; // a byte order mark, skipped as nlohmann does
        skip_space();
        const bool is_object = peek() == '{';
        value(0);
        skip_space();
        if (mAt != mText.size()) fail("unexpected text after the JSON value");
        if (!is_object) throw SyntaxError("must be a JSON object");
    }

private:
    [[noreturn]] void fail(const std::string& what) const
    {
        throw SyntaxError("not JSON text: " + what + " at byte " + std::to_string(mAt));
    }

    // The next byte, or '\0' at the end (which no rule accepts).
    char peek() const { return mAt < mText.size() ? mText[mAt] : '\0'; }
    bool at_end() const { return mAt >= mText.size(); }

    void skip_space()
    {
        while (!at_end() && (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r')) ++mAt;
    }

    void expect(char c)
    {
        if (at_end() || peek() != c) fail(std::string("expected '") + c + "'");
        ++mAt;
    }

    void value(int depth)
    {
        if (at_end()) fail("unexpected end of text");
        switch (peek()) {
        case '{': object(depth + 1); return;
        case '[': array(depth + 1); return;
        case '"': string(); return;
        case 't': literal("true"); return;
        case 'f': literal("false"); return;
        case 'n': literal("null"); return;
        default: number();
        }
    }

    void enter(int depth) const
    {
        if (depth > max_json_nesting)
            throw SyntaxError("JSON nested deeper than " + std::to_string(max_json_nesting) +
                              " levels at byte " + std::to_string(mAt));
    }

    void object(int depth)
    {
        enter(depth);
        ++mAt;
        std::set<std::string> keys;
        skip_space();
        if (peek() == '}') {
            ++mAt;
            return;
        }
        for (;;) {
            skip_space();
            const std::size_t key_at = mAt;
            if (peek() != '"') fail("expected a string key");
            if (!keys.insert(string()).second)
                throw SyntaxError("key " + std::string(mText.substr(key_at, mAt - key_at)) +
                                  " appears twice in the same object");
            skip_space();
            expect(':');
            skip_space();
            value(depth);
            skip_space();
            if (peek() == '}') break;
            expect(',');
        }
        ++mAt;
    }

    void array(int depth)
    {
        enter(depth);
        ++mAt;
        skip_space();
        if (peek() == ']') {
            ++mAt;
            return;
        }
        for (;;) {
            skip_space();
            value(depth);
            skip_space();
            if (peek() == ']') break;
            expect(',');
        }
        ++mAt;
    }

    void literal(std::string_view word)
    {
        if (mText.substr(mAt, word.size()) != word) fail("invalid literal");
        mAt += word.size();
    }

    std::uint32_t hex4()
    {
        std::uint32_t v = 0;
        for (int k = 0; k < 4; ++k) {
            const int h = hex_value(peek());
            if (h < 0) fail("\\u must be followed by four hexadecimal digits");
            v = (v << 4) | static_cast<std::uint32_t>(h);
            ++mAt;
        }
        return v;
    }

    // The code point of a \u escape (the "\u" already read), joining a surrogate pair.
    std::uint32_t escaped_code_point()
    {
        const std::uint32_t first = hex4();
        if (first >= 0xDC00 && first <= 0xDFFF) fail("a low surrogate without a high one before it");
        if (first < 0xD800 || first > 0xDBFF) return first;
        if (mText.substr(mAt, 2) != "\\u") fail("a high surrogate without a low one after it");
        mAt += 2;
        const std::uint32_t second = hex4();
        if (second < 0xDC00 || second > 0xDFFF) fail("a high surrogate without a low one after it");
        return 0x10000 + ((first - 0xD800) << 10) + (second - 0xDC00);
    }

    void escape(std::string& out)
    {
        const char c = peek();
        ++mAt;
        switch (c) {
        case '"': out += '"'; return;
        case '\\': out += '\\'; return;
        case '/': out += '/'; return;
        case 'b': out += '\b'; return;
        case 'f': out += '\f'; return;
        case 'n': out += '\n'; return;
        case 'r': out += '\r'; return;
        case 't': out += '\t'; return;
        case 'u': append_utf8(out, escaped_code_point()); return;
        default: --mAt; fail("invalid escape");
        }
    }

    // Reads a string and returns it decoded, so that "a" and "\u0061" are the same key.
    std::string string()
    {
        ++mAt;
        std::string decoded;
        for (;;) {
            if (at_end()) fail("unterminated string");
            const char c = peek();
            if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
            ++mAt;
            if (c == '"') return decoded;
            if (c == '\\')
                escape(decoded);
            else
                decoded += c;
        }
    }

    std::size_t digits()
    {
        const std::size_t from = mAt;
        while (is_digit(peek())) ++mAt;
        return mAt - from;
    }

    void number()
    {
        const std::size_t from = mAt;
        if (peek() == '-') ++mAt;
        if (peek() == '0')
            ++mAt;
        else if (digits() == 0)
            fail("invalid value");
        if (peek() == '.') {
            ++mAt;
            if (digits() == 0) fail("expected a digit after the decimal point");
        }
        if ((peek() == 'e' || peek() == 'E')) {
            ++mAt;
            if ((peek() == '+' || peek() == '-')) ++mAt;
            if (digits() == 0) fail("expected a digit in the exponent");
        }
        check_range(mText.substr(from, mAt - from), from);
    }

    // nlohmann refuses a number whose magnitude overflows a double (and rounds an underflow to 0).
    void check_range(std::string_view text, std::size_t from) const
    {
        double v = 0.0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (ec == std::errc::result_out_of_range && overflows(text))
            throw SyntaxError("not JSON text: number overflow parsing '" + std::string(text) + "' at byte " +
                              std::to_string(from));
    }

    // For a number out of the double range: true when it is too large rather than too small, from
    // the position of its first significant digit (the two cases are 600 decades apart).
    static bool overflows(std::string_view text)
    {
        long long order = 0; // decimal exponent of the first significant digit, within one
        bool seen_point = false;
        bool significant = false;
        std::size_t k = text.front() == '-' ? 1 : 0;
        for (; k < text.size() && text[k] != 'e' && text[k] != 'E'; ++k) {
            if (text[k] == '.') {
                seen_point = true;
            } else if (!significant && text[k] == '0') {
                order -= seen_point ? 1 : 0;
            } else {
                significant = true;
                order += seen_point ? 0 : 1;
            }
        }
        long long exponent = 0;
        if (k < text.size()) {
            const std::string_view e = text.substr(k + 1);
            const std::size_t skip = !e.empty() && e.front() == '+' ? 1 : 0;
            const auto [end, ec] = std::from_chars(e.data() + skip, e.data() + e.size(), exponent);
            if (ec == std::errc::result_out_of_range) return e.front() != '-';
        }
        return order + exponent > 0;
    }

    std::string_view mText;
    std::size_t mAt = 0;
};

} // namespace

std::string json_object_problem(std::string_view text)
{
    try {
        SyntaxChecker(text).check_object_document();
    } catch (const SyntaxError& e) {
        return e.what();
    }
    return "";
}

} // namespace meko::detail
