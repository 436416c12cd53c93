// The REXX oracle: runs a script under Regina REXX with a host that behaves like rsc's
// PrintingHost, and prints one line per event so the tests can compare it with our
// interpreter: `SAY text`, `CMD text` (RAYSTORM, RAYSTORM.n), `SKIP ENV text` (any other
// environment, answered RC 0 without running anything) and finally `END n`, where n is 0
// for a normal end or the REXX error number the program stopped with.
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#define INCL_RXSYSEXIT
#define INCL_RXSHV
#define INCL_RXFUNC
#define INCL_RXSUBCOM
#include "script/command.h"

#include <rexxsaa.h>

namespace {

std::string upper(std::string_view s) {
    std::string u(s);
    for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return u;
}

// The names rsc's interpreter sends to the renderer.
bool isRayStorm(std::string_view env) {
    std::string u = upper(env);
    if (u == "RAYSTORM") return true;
    if (u.rfind("RAYSTORM.", 0) != 0 || u.size() == 9) return false;
    for (size_t i = 9; i < u.size(); ++i)
        if (!std::isdigit(static_cast<unsigned char>(u[i]))) return false;
    return true;
}

// Every line goes through printf with explicit lengths: REXX strings may hold NULs.
void emit(const char* tag, std::string_view text) {
    std::fputs(tag, stdout);
    std::fputc(' ', stdout);
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fputc('\n', stdout);
}

void setResult(const std::string& value) {
    SHVBLOCK block{};
    char name[] = "RESULT";
    MAKERXSTRING(block.shvname, name, 6);
    block.shvnamelen = 6;
    MAKERXSTRING(block.shvvalue, const_cast<char*>(value.data()), value.size());
    block.shvvaluelen = value.size();
    // ARexx with OPTIONS RESULTS drops RESULT when a command answers without a string.
    block.shvcode = value.empty() ? RXSHV_DROPV : RXSHV_SET;
    RexxVariablePool(&block);
}

void setReturnCode(RXSTRING& retc, int rc) {
    std::string text = std::to_string(rc);
    // Regina hands us a buffer of RXAUTOBUFLEN bytes; an int always fits.
    std::memcpy(retc.strptr, text.data(), text.size());
    retc.strlength = text.size();
}

LONG APIENTRY commandExit(LONG function, LONG subfunction, PEXIT parameter) {
    if (function != RXCMD || subfunction != RXCMDHST) return RXEXIT_NOT_HANDLED;
    auto* p = reinterpret_cast<RXCMDHST_PARM*>(parameter);
    std::string_view env(reinterpret_cast<const char*>(p->rxcmd_address), p->rxcmd_addressl);
    std::string_view text(p->rxcmd_command.strptr, p->rxcmd_command.strlength);
    if (isRayStorm(env)) {
        emit("CMD", text);
        rs::PrintingHost host([](const rs::Command&) {});
        rs::Reply reply = host.send(rs::Command{std::string(text), {}, false});
        setResult(reply.result);
        setReturnCode(p->rxcmd_retc, reply.rc);
    } else {
        emit("SKIP", upper(env) + " " + std::string(text));
        setResult("");
        setReturnCode(p->rxcmd_retc, 0);
    }
    p->rxcmd_flags.rxfcfail = 0;
    p->rxcmd_flags.rxfcerr = 0;
    return RXEXIT_HANDLED;
}

LONG APIENTRY sayExit(LONG function, LONG subfunction, PEXIT parameter) {
    if (function != RXSIO) return RXEXIT_NOT_HANDLED;
    if (subfunction == RXSIOSAY) {
        auto* p = reinterpret_cast<RXSIOSAY_PARM*>(parameter);
        emit("SAY", std::string_view(p->rxsio_string.strptr, p->rxsio_string.strlength));
        return RXEXIT_HANDLED;
    }
    return RXEXIT_NOT_HANDLED;
}

APIRET APIENTRY unusedSubcom(PRXSTRING, PUSHORT flags, PRXSTRING) {
    *flags = RXSUBCOM_OK;
    return 0;
}

// SHOW('P', name) as rsc answers it (Regina's own SHOW has no 'P'): 1 for the renderer's
// port names, 0 for any other port.
APIRET APIENTRY showFunction(PCSZ, ULONG argc, PRXSTRING argv, PCSZ, PRXSTRING result) {
    if (argc < 2 || argv[0].strlength < 1 || std::toupper(argv[0].strptr[0]) != 'P') return 40;
    bool present = isRayStorm(std::string_view(argv[1].strptr, argv[1].strlength));
    result->strptr[0] = present ? '1' : '0';
    result->strlength = 1;
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: rexx_oracle ./script\n");
        return 2;
    }
    RexxRegisterSubcomExe("RAYSTORM", unusedSubcom, nullptr);
    RexxRegisterExitExe("RS_CMD", commandExit, nullptr);
    RexxRegisterExitExe("RS_SIO", sayExit, nullptr);
    RexxRegisterFunctionExe("SHOW", showFunction);
    RXSYSEXIT exits[] = {{const_cast<char*>("RS_CMD"), RXCMD},
                         {const_cast<char*>("RS_SIO"), RXSIO},
                         {nullptr, RXENDLST}};
    short rc = 0;
    RXSTRING result{};
    // Restricted ("safe") mode: Regina itself runs ADDRESS COMMAND and SYSTEM in the shell,
    // past the RXCMD exit, and safe mode turns that (and file I/O) into error 95 instead.
    APIRET ret = RexxStart(0, nullptr, argv[1], nullptr, "RAYSTORM", RXCOMMAND | RXRESTRICTED,
                           exits, &rc, &result);
    std::fflush(stdout);
    // RexxStart answers a negative REXX error number when the program died of an error.
    long status = static_cast<long>(static_cast<int>(ret));
    std::printf("END %ld\n", status < 0 ? -status : 0L);
    if (result.strptr) RexxFreeMemory(result.strptr);
    return 0;
}
