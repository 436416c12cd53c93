#include "script/command.h"

#include "base/error_codes.h"

#include <cctype>
#include <cstdlib>

namespace rs {

Reply PrintingHost::send(const Command& command) {
    sink_(command);
    Reply reply;
    // GETERRORSTR is the only command whose answer a script can use; give it its text so
    // a script's error footer reads the same as it would against the renderer.
    std::string_view t = command.text;
    while (!t.empty() && std::isspace(static_cast<unsigned char>(t.front()))) t.remove_prefix(1);
    constexpr std::string_view kWord = "GETERRORSTR";
    if (t.size() > kWord.size() && std::isspace(static_cast<unsigned char>(t[kWord.size()]))) {
        bool match = true;
        for (size_t i = 0; i < kWord.size(); ++i)
            if (std::toupper(static_cast<unsigned char>(t[i])) != kWord[i]) match = false;
        if (match) {
            int code = std::atoi(std::string(t.substr(kWord.size())).c_str());
            reply.result = std::string(errorText(code).value_or("Wrong error number"));
        }
    }
    return reply;
}

} // namespace rs
