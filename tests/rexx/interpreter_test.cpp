// The interpreter as rsc uses it: commands and replies, SAY, sandbox rules, limits, and a
// located error for every kind of mistake.
#include "harness.h"
#include "rexx/rexx.h"

#include <chrono>
#include <functional>
#include <gtest/gtest.h>

using namespace rs;

namespace {

// A host that records every command and answers with `answer`.
struct ScriptedHost : CommandHost {
    std::vector<Command> commands;
    std::function<Reply(const Command&)> answer = [](const Command&) { return Reply{}; };
    Reply send(const Command& c) override {
        commands.push_back(c);
        return answer(c);
    }
};

struct Outcome {
    std::unique_ptr<SourceFile> file;
    DiagnosticEngine diags;
    bool ok = false;
    std::vector<std::string> says;
    std::vector<std::string> errors;
    std::vector<std::string> warnings;
    const Diagnostic* firstError() const {
        for (const auto& d : diags.all())
            if (d.severity == Severity::Error) return &d;
        return nullptr;
    }
    int errorNumber() const {
        const Diagnostic* d = firstError();
        return d ? rexx::test::rexxErrorNumber(d->message) : 0;
    }
};

std::unique_ptr<Outcome> runWith(const std::string& text, CommandHost& host,
                                 const rexx::Options& options = {}) {
    auto o = std::make_unique<Outcome>();
    o->file = std::make_unique<SourceFile>("scene.ray", text);
    o->ok = rexx::run(*o->file, host, o->diags, options);
    for (const auto& d : o->diags.all()) {
        if (d.severity == Severity::Note) o->says.push_back(d.message);
        if (d.severity == Severity::Error) o->errors.push_back(d.message);
        if (d.severity == Severity::Warning) o->warnings.push_back(d.message);
    }
    return o;
}

std::unique_ptr<Outcome> run(const std::string& text, const rexx::Options& options = {}) {
    ScriptedHost host;
    return runWith(text, host, options);
}

// The one error a program stops with: its REXX number, line and column.
void expectError(const std::string& text, int number, uint32_t line, uint32_t column) {
    SCOPED_TRACE(text);
    auto o = run(text);
    EXPECT_FALSE(o->ok);
    const Diagnostic* d = o->firstError();
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(rexx::test::rexxErrorNumber(d->message), number) << d->message;
    EXPECT_EQ(d->where.line, line) << d->message;
    EXPECT_EQ(d->where.column, column) << d->message;
    EXPECT_EQ(o->errors.size(), 1u);
}

} // namespace

TEST(RexxInterpreter, CommandsGoToTheHostWithTheirClause) {
    ScriptedHost host;
    auto o = runWith("/* */\naddress RAYSTORM.1\n  'SPHERE s <0,0,0>' 1+1\nCLEANUP\n", host);
    ASSERT_TRUE(o->ok);
    ASSERT_EQ(host.commands.size(), 2u);
    EXPECT_EQ(host.commands[0].text, "SPHERE s <0,0,0> 2");
    EXPECT_EQ(host.commands[0].where.line, 3u);
    EXPECT_EQ(host.commands[0].where.column, 3u);
    EXPECT_EQ(host.commands[0].where.file, o->file.get());
    EXPECT_FALSE(host.commands[0].columnsExact);
    EXPECT_EQ(host.commands[1].text, "CLEANUP");
}

TEST(RexxInterpreter, EveryRayStormPortNameIsTheHost) {
    ScriptedHost host;
    auto o = runWith(
        "/* */\n'A'\naddress raystorm.2; 'B'\naddress 'RayStorm'; 'C'\naddress RAYSTORMX; 'D'\n"
        "address RAYSTORM.; 'E'\n",
        host);
    ASSERT_TRUE(o->ok);
    ASSERT_EQ(host.commands.size(), 3u);
    EXPECT_EQ(host.commands[2].text, "C");
    ASSERT_EQ(o->warnings.size(), 2u);
    EXPECT_NE(o->warnings[0].find("RAYSTORMX"), std::string::npos);
}

TEST(RexxInterpreter, OtherEnvironmentsAreSkippedWithAWarning) {
    ScriptedHost host;
    auto o =
        runWith("/* */\naddress COMMAND 'RayStorm_Start'\naddress command WaitForPort RAYSTORM.1\n"
                "say rc\n'MORE'\n",
                host);
    ASSERT_TRUE(o->ok);
    EXPECT_EQ(host.commands.size(), 1u);
    ASSERT_EQ(o->warnings.size(), 2u);
    EXPECT_EQ(o->warnings[0], "command for ADDRESS COMMAND skipped (rsc only sends commands to "
                              "RAYSTORM): RayStorm_Start");
    EXPECT_EQ(o->warnings[1], "command for ADDRESS COMMAND skipped (rsc only sends commands to "
                              "RAYSTORM): WAITFORPORT RAYSTORM.1");
    EXPECT_EQ(o->says, std::vector<std::string>{"0"});
    const Diagnostic& w = o->diags.all()[0];
    EXPECT_EQ(w.where.line, 2u);
    EXPECT_EQ(w.where.column, 1u);
}

TEST(RexxInterpreter, ShowAnswersForTheRendererOnly) {
    auto o = run("/* */\nsay show('P','RAYSTORM.1') show('p', 'raystorm.12') show('P','RAYSTORM') "
                 "show('P','SCENARIO.1') show('P','RAYSTORM.X') show('L', 'rexxmathlib.library')\n"
                 "IF ~show('P','RAYSTORM.1') THEN DO\n address COMMAND 'RayStorm_Start'\nEND\n");
    ASSERT_TRUE(o->ok);
    EXPECT_EQ(o->says, std::vector<std::string>{"1 1 1 0 0 0"});
    EXPECT_TRUE(o->warnings.empty());
}

TEST(RexxInterpreter, SayIsANoteAtItsClause) {
    auto o = run("/* */\n  say 'Error' 24 'in line' 3 ':'\n");
    ASSERT_TRUE(o->ok);
    ASSERT_EQ(o->diags.all().size(), 1u);
    const Diagnostic& d = o->diags.all()[0];
    EXPECT_EQ(d.severity, Severity::Note);
    EXPECT_EQ(d.message, "Error 24 in line 3 :");
    EXPECT_EQ(d.where.line, 2u);
    EXPECT_EQ(d.where.column, 3u);
}

TEST(RexxInterpreter, ReturnCodeAndSignalOnError) {
    ScriptedHost host;
    host.answer = [](const Command& c) { return Reply{c.text == "BAD" ? 24 : 0, "", false}; };
    auto o = runWith("/* */\nsignal on error\n'GOOD'\nsay rc\n'BAD'\nsay 'not reached'\nexit 0\n"
                     "error:\nsay 'Error' rc 'in line' sigl condition('C') condition('D')\n",
                     host);
    ASSERT_TRUE(o->ok);
    EXPECT_EQ(o->says, (std::vector<std::string>{"0", "Error 24 in line 5 ERROR BAD"}));
}

TEST(RexxInterpreter, AnUntrappedErrorOnlySetsRc) {
    ScriptedHost host;
    host.answer = [](const Command&) { return Reply{23, "", false}; };
    auto o = runWith("/* */\n'X'\nsay rc\n'Y'\n", host);
    EXPECT_TRUE(o->ok);
    EXPECT_EQ(host.commands.size(), 2u);
    EXPECT_EQ(o->says, std::vector<std::string>{"23"});
}

TEST(RexxInterpreter, NegativeReturnCodeIsAFailure) {
    ScriptedHost host;
    host.answer = [](const Command&) { return Reply{-1, "", false}; };
    auto o = runWith("/* */\nsignal on failure\n'X'\nexit\nfailure: say 'failure' rc\n", host);
    EXPECT_TRUE(o->ok);
    EXPECT_EQ(o->says, std::vector<std::string>{"failure -1"});
    // Without a FAILURE trap the ERROR trap takes it.
    o = runWith("/* */\nsignal on error\n'X'\nexit\nerror: say 'error' rc\n", host);
    EXPECT_EQ(o->says, std::vector<std::string>{"error -1"});
}

TEST(RexxInterpreter, CallOnErrorComesBack) {
    ScriptedHost host;
    host.answer = [](const Command& c) { return Reply{c.text == "BAD" ? 5 : 0, "", false}; };
    auto o = runWith("/* */\ncall on error name handler\n'BAD'\nsay 'back' rc\n'BAD'\nexit\n"
                     "handler: say 'handler' rc sigl condition('I') condition('S'); return\n",
                     host);
    ASSERT_TRUE(o->ok);
    EXPECT_EQ(o->says, (std::vector<std::string>{"handler 5 3 CALL DELAY", "back 5",
                                                 "handler 5 5 CALL DELAY"}));
}

TEST(RexxInterpreter, HostStopEndsTheProgramAtOnce) {
    ScriptedHost host;
    host.answer = [](const Command& c) { return Reply{24, "", c.text == "STOP"}; };
    auto o = runWith("/* */\n'A'\n'STOP'\n'C'\n", host);
    EXPECT_FALSE(o->ok);
    EXPECT_EQ(host.commands.size(), 2u);
    ScriptedHost stopper;
    stopper.answer = [](const Command&) { return Reply{24, "", true}; };
    o = runWith("/* */\nsignal on error\n'A'\n'B'\nerror: say 'handler'\n", stopper);
    EXPECT_FALSE(o->ok);
    EXPECT_EQ(stopper.commands.size(), 1u);
    EXPECT_TRUE(o->says.empty());
    EXPECT_TRUE(o->errors.empty()); // the host has reported it
}

TEST(RexxInterpreter, ResultWithOptionsResults) {
    ScriptedHost host;
    host.answer = [](const Command& c) {
        Reply r;
        if (c.text == "GETERRORSTR 24") r.result = "Surface not defined";
        return r;
    };
    auto o =
        runWith("/* */\n'GETERRORSTR 24'\nsay result\noptions results\nGETERRORSTR 24\nsay result\n"
                "'OTHER'\nsay result\n",
                host);
    ASSERT_TRUE(o->ok);
    EXPECT_EQ(o->says, (std::vector<std::string>{"RESULT", "Surface not defined", "RESULT"}));
}

TEST(RexxInterpreter, PrintingHostAnswersGetErrorStr) {
    rexx::test::Run r =
        rexx::test::runOurs("x.ray", "/* */\noptions results\nGETERRORSTR 24\nsay result\n");
    EXPECT_EQ(r.events,
              (std::vector<std::string>{"CMD GETERRORSTR 24", "SAY Surface not defined", "END 0"}));
}

TEST(RexxInterpreter, SyntaxErrorsAreFoundBeforeAnythingRuns) {
    ScriptedHost host;
    auto o = runWith("/* */\nsay 'hello'\n'CMD'\ndo i = 1 to 3\n  say i\n", host);
    EXPECT_FALSE(o->ok);
    EXPECT_TRUE(host.commands.empty());
    EXPECT_TRUE(o->says.empty());
    ASSERT_EQ(o->errors.size(), 1u);
    EXPECT_EQ(o->errors[0], "REXX error 14: Incomplete DO/SELECT/IF: DO has no matching END");
    std::string text = DiagnosticEngine::format(*o->firstError());
    EXPECT_EQ(
        text.substr(0, text.find('\n')),
        "scene.ray:4:1: error: REXX error 14: Incomplete DO/SELECT/IF: DO has no matching END");
}

TEST(RexxInterpreter, SyntaxErrorInEveryInstruction) {
    expectError("/* */\nsay 'abc\n", 6, 2, 5);
    expectError("/* */\nsay 1\n/* open\n comment\n", 6, 3, 1);
    expectError("/* */\nsay \"<\"x\n", 15, 2, 5);
    expectError("/* */\nsay '4g'x\n", 15, 2, 5);
    expectError("/* */\nsay '12 3'x\n", 15, 2, 5);
    expectError("/* */\nsay 1 ` 2\n", 13, 2, 7);
    expectError("/* */\ndo i = 1 to 2\nsay i\n", 14, 2, 1);
    expectError("/* */\nselect\nwhen 1 then nop\n", 14, 2, 1);
    expectError("/* */\nif 1 then\n", 14, 2, 1);
    expectError("/* */\nif 1 then nop; else\n", 14, 2, 16);
    expectError("/* */\nsay 1\nend\n", 10, 3, 1);
    expectError("/* */\ndo i = 1 to 2\nend j\n", 10, 3, 1);
    expectError("/* */\ndo 2\nend j\n", 10, 3, 1);
    expectError("/* */\nif 1 say 2\n", 18, 2, 1);
    expectError("/* */\nif 1\nsay 2\n", 18, 3, 1);
    expectError("/* */\nelse say 1\n", 8, 2, 1);
    expectError("/* */\nthen say 1\n", 8, 2, 1);
    expectError("/* */\nwhen 1 then say 1\n", 9, 2, 1);
    expectError("/* */\notherwise\n", 9, 2, 1);
    expectError("/* */\nselect\nsay 1\nend\n", 7, 3, 1);
    expectError("/* */\nselect\nwhen 1 then nop\nsay 2\nend\n", 7, 4, 1);
    expectError("/* */\nx = (1 + 2\n", 36, 2, 5);
    expectError("/* */\nx = left('a', 1\n", 36, 2, 9);
    expectError("/* */\nx = 1 +\n", 35, 2, 8);
    expectError("/* */\nsay )\n", 37, 2, 5);
    expectError("/* */\nsay (1, 2)\n", 37, 2, 7);
    expectError("/* */\n1abc = 2\n", 31, 2, 1);
    expectError("/* */\ndo 1x = 1 to 2; end\n", 31, 2, 4);
    expectError("/* */\ndo i = 1 to 2 to 3; end\n", 27, 2, 15);
    expectError("/* */\ndo i = 1 while 1 until 0; end\n", 27, 2, 18);
    expectError("/* */\nparse foo x\n", 25, 2, 7);
    expectError("/* */\nparse linein x\n", 25, 2, 7);
    expectError("/* */\nparse var 5 x\n", 20, 2, 11);
    expectError("/* */\nparse value 'a' x\n", 38, 2, 18);
    expectError("/* */\nparse arg x +y\n", 38, 2, 14);
    expectError("/* */\nnumeric precision 5\n", 25, 2, 9);
    expectError("/* */\ncall on novalue\n", 25, 2, 9);
    expectError("/* */\nsignal on nothing\n", 25, 2, 11);
    expectError("/* */\nsignal on error name\n", 19, 2, 21);
    expectError("/* */\ncall (x)\n", 19, 2, 6);
    expectError("/* */\nsignal\n", 19, 2, 7);
    expectError("/* */\ndrop 5\n", 20, 2, 6);
    expectError("/* */\nx: procedure expose 'a'\n", 20, 2, 21);
    expectError("/* */\nupper (x)\n", 20, 2, 7);
    expectError("/* */\naddress cmd 'x' with input\n", 25, 2, 17);
    expectError("/* */\naddress +\n", 19, 2, 9);
    expectError("/* */\ninterpret\n", 35, 2, 1);
    expectError("/* */\nnop 1\n", 21, 2, 5);
    expectError("/* */\nleave 1\n", 20, 2, 7);
    expectError("/* */\ntrace (x)\n", 24, 2, 7);
    expectError("/* */\nif 1 then lab: nop\n", 47, 2, 11);
}

TEST(RexxInterpreter, RunTimeErrorsAreLocated) {
    expectError("/* */\nx = 'a'\nsay x + 1\n", 41, 3, 5);
    expectError("/* */\nsay 1 / 0\n", 42, 2, 7);
    expectError("/* */\nif 2 then nop\n", 34, 2, 4);
    expectError("/* */\nsignal nowhere\n", 16, 2, 1);
    expectError("/* */\nsay left('a', -1)\n", 40, 2, 5);
    expectError("/* */\nsay nosuch(1)\n", 43, 2, 5);
    expectError("/* */\nx = f()\nexit\nf: return\n", 44, 2, 5);
    expectError("/* */\nleave\n", 28, 2, 1);
    expectError("/* */\ndo i = 1 to 2\n  iterate j\nend\n", 28, 3, 3);
    expectError("/* */\nprocedure\n", 17, 2, 1);
    expectError("/* */\ncall f\nexit\nf: nop\nprocedure\n", 17, 5, 1);
    expectError("/* */\nnumeric digits 0\n", 33, 2, 1);
    expectError("/* */\nnumeric digits 5000\n", 33, 2, 16);
    expectError("/* */\nnumeric fuzz 9\n", 33, 2, 1);
    expectError("/* */\nnumeric form 'X'\n", 33, 2, 1);
    expectError("/* */\ntrace 'Z'\n", 24, 2, 1);
    expectError("/* */\ndo 'a'\nend\n", 26, 2, 4);
    expectError("/* */\ndo -1\nend\n", 33, 2, 4);
    expectError("/* */\ndo i = 1 to 'z'\nend\n", 41, 2, 13);
    expectError("/* */\nselect\nwhen 0 then nop\nend\n", 7, 2, 1);
    expectError("/* */\ninterpret 'do'\n", 14, 2, 1);
    expectError("/* */\ninterpret 'x: nop'\n", 47, 2, 1);
    expectError("/* */\nsay 2 ** 0.5\n", 26, 2, 7);
    expectError("/* */\nsay 1e999999999 * 10\n", 42, 2, 17);
    expectError("/* */\nsay d2x(-1)\n", 40, 2, 5);
    expectError("/* */\nsay x2d('xyz')\n", 40, 2, 5);
    expectError("/* */\nsay value('x', 1, 'ENVIRONMENT')\n", 40, 2, 5);
    expectError("/* */\nsignal on syntax name nolabel\nsay 1 + 'a'\n", 16, 3, 9);
}

TEST(RexxInterpreter, SyntaxTrapCatchesErrors) {
    auto o = run("/* */\nsignal on syntax\nsay 1 + 'a'\nexit\nsyntax: say rc sigl errortext(rc)\n");
    ASSERT_TRUE(o->ok);
    EXPECT_EQ(o->says, std::vector<std::string>{"41 3 Bad arithmetic conversion"});
}

TEST(RexxInterpreter, EndlessLoopStopsQuickly) {
    auto start = std::chrono::steady_clock::now();
    auto o = run(
        "/* */\nsignal on syntax\ni = 0\ndo forever\n  i = i + 1\nend\nsyntax: say 'trapped'\n");
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_FALSE(o->ok);
    EXPECT_EQ(o->errorNumber(), 5);
    EXPECT_TRUE(o->says.empty()); // a limit is not trappable
    const Diagnostic* d = o->firstError();
    ASSERT_NE(d, nullptr);
    EXPECT_TRUE(d->where.line == 4 || d->where.line == 5 || d->where.line == 6) << d->where.line;
#if defined(__SANITIZE_ADDRESS__)
    const double limit = 60.0; // sanitizers make every clause several times slower
#else
    const double limit = 10.0;
#endif
    EXPECT_LT(seconds, limit);
    std::printf("endless loop stopped after %.2f s\n", seconds);
}

TEST(RexxInterpreter, LegitimateLongLoopsPass) {
    // Three million clauses, as a long animation script might run.
    auto o = run("/* */\nn = 0\ndo i = 1 to 1000000\n  n = n + 1\n  x = i * 2\nend\nsay n x\n");
    ASSERT_TRUE(o->ok) << (o->errors.empty() ? "" : o->errors[0]);
    EXPECT_EQ(o->says, std::vector<std::string>{"1000000 2000000"});
}

TEST(RexxInterpreter, ClauseLimitIsAnOption) {
    rexx::Options small;
    small.maxClauses = 100;
    auto o = run("/* */\ndo i = 1 to 1000\nend\n", small);
    EXPECT_EQ(o->errorNumber(), 5);
    EXPECT_NE(o->errors[0].find("more than 100 clauses"), std::string::npos);
}

TEST(RexxInterpreter, RunawayRecursionStops) {
    auto o =
        run("/* */\ncall down 1\nexit\ndown: procedure\n  arg n\n  call down n + 1\n  return\n");
    EXPECT_FALSE(o->ok);
    EXPECT_EQ(o->errorNumber(), 11);
    EXPECT_EQ(o->firstError()->where.line, 6u);
    o = run("/* */\nsay f(1)\nexit\nf: return f(arg(1) + 1)\n");
    EXPECT_EQ(o->errorNumber(), 11);
    o = run("/* */\ns = 'interpret s'\ninterpret s\n");
    EXPECT_EQ(o->errorNumber(), 11);
}

TEST(RexxInterpreter, DeepButFiniteRecursionWorks) {
    auto o = run("/* */\nsay depth(150)\nexit\ndepth: procedure\n  if arg(1) = 0 then return 0\n"
                 "  return 1 + depth(arg(1) - 1)\n");
    ASSERT_TRUE(o->ok);
    EXPECT_EQ(o->says, std::vector<std::string>{"150"});
}

TEST(RexxInterpreter, SandboxedFunctionsAreErrors) {
    for (const char* call :
         {"open('f', 'x.txt', 'W')", "writeln('f', 'x')", "readln('f')", "linein('x')",
          "lineout('x', 'y')", "charin('x')", "stream('x')", "date()", "time('E')",
          "addlib('rexxmathlib.library', 0, -30, 0)", "delay(50)", "getclip('x')"}) {
        SCOPED_TRACE(call);
        auto o = run(std::string("/* */\nx = ") + call + "\n");
        EXPECT_FALSE(o->ok);
        EXPECT_EQ(o->errorNumber(), 48);
        ASSERT_FALSE(o->errors.empty());
        EXPECT_NE(o->errors[0].find("not available in rsc"), std::string::npos);
    }
    auto o = run("/* */\ncall external_thing 1\n");
    EXPECT_EQ(o->errorNumber(), 43);
    o = run("/* */\npull x\n");
    EXPECT_EQ(o->errorNumber(), 48);
    o = run("/* */\nparse external x\n");
    EXPECT_EQ(o->errorNumber(), 48);
}

TEST(RexxInterpreter, RandomIsDeterministic) {
    const char* program = "/* */\nsay random() random(1, 6) random(10) random(5, 5)\nsay random(0, "
                          "99, 7) random(0, 99)\n"
                          "say random(0, 99, 7) random(0, 99)\n";
    auto a = run(program);
    auto b = run(program);
    ASSERT_TRUE(a->ok);
    EXPECT_EQ(a->says, b->says);
    ASSERT_EQ(a->says.size(), 3u);
    EXPECT_EQ(a->says[1], a->says[2]); // the same seed gives the same sequence
    rexx::Options other;
    other.randomSeed = 42;
    auto c = run(program, other);
    EXPECT_NE(a->says[0], c->says[0]);
    auto d = run(
        "/* */\ndo 200\n  r = random(3, 7)\n  if r < 3 | r > 7 then say 'out of range' r\nend\n");
    EXPECT_TRUE(d->ok);
    EXPECT_TRUE(d->says.empty());
    EXPECT_EQ(run("/* */\nsay random(0, 100001)\n")->errorNumber(), 40);
}

TEST(RexxInterpreter, MathFunctions) {
    auto o = run("/* */\nsay sin(0) cos(0) sqrt(2) sqrt(16) exp(1) log(exp(1)) log10(1000) pow(2, "
                 "0.5) pow(2, 10)\n"
                 "say atan(1) * 4 asin(1) acos(1) tan(0)\nnumeric digits 5\nsay sqrt(2) sin(1)\n");
    ASSERT_TRUE(o->ok) << (o->errors.empty() ? "" : o->errors[0]);
    EXPECT_EQ(o->says, (std::vector<std::string>{"0 1 1.41421356 4 2.71828183 1 3 1.41421356 1024",
                                                 "3.14159265 1.57079633 0 0", "1.4142 0.84147"}));
    EXPECT_EQ(run("/* */\nsay sqrt(-1)\n")->errorNumber(), 40);
    EXPECT_EQ(run("/* */\nsay log(0)\n")->errorNumber(), 40);
    EXPECT_EQ(run("/* */\nsay asin(2)\n")->errorNumber(), 40);
}

TEST(RexxInterpreter, ParseSourceVersionNumeric) {
    auto o =
        run("/* */\nparse source s\nsay s\nparse version v\nsay word(v, 2)\nnumeric digits 12\n"
            "parse numeric n\nsay n\ncall f\nexit\nf: parse source s; say word(s, 2); return\n");
    ASSERT_TRUE(o->ok);
    EXPECT_EQ(o->says, (std::vector<std::string>{"RSC COMMAND scene.ray", "5.00", "12 0 SCIENTIFIC",
                                                 "SUBROUTINE"}));
}

TEST(RexxInterpreter, OptionsAndTraceAreAccepted) {
    auto o =
        run("/* */\noptions results arexx_bifs failat 20 cache\ntrace ?r\nsay trace()\ntrace off\n"
            "trace value 'N'\nsay trace()\n");
    ASSERT_TRUE(o->ok);
    EXPECT_EQ(o->says, (std::vector<std::string>{"?R", "N"}));
}

TEST(RexxInterpreter, FailAtTurnsLargeReturnCodesIntoFailures) {
    ScriptedHost host;
    host.answer = [](const Command& c) { return Reply{c.text == "BIG" ? 20 : 5, "", false}; };
    auto o = runWith(
        "/* */\noptions failat 10\nsignal on failure\ncall on error name e\n'SMALL'\n'BIG'\nexit\n"
        "e: say 'error' rc; return\nfailure: say 'failure' rc\n",
        host);
    EXPECT_EQ(o->says, (std::vector<std::string>{"error 5", "failure 20"}));
}

TEST(RexxInterpreter, LooksLikeRexx) {
    EXPECT_TRUE(rexx::looksLikeRexx("/* scene */\n"));
    EXPECT_TRUE(rexx::looksLikeRexx("  \n\t/**/"));
    EXPECT_FALSE(rexx::looksLikeRexx("SETSCREEN 160 128\n"));
    EXPECT_FALSE(rexx::looksLikeRexx("// comment\n/* */"));
    EXPECT_FALSE(rexx::looksLikeRexx(""));
    EXPECT_FALSE(rexx::looksLikeRexx("/"));
}

TEST(RexxInterpreter, OddInputsDoNotCrash) {
    EXPECT_TRUE(run("")->ok);
    EXPECT_TRUE(run("/* only a comment */")->ok);
    EXPECT_TRUE(run("/* */\n;;;\n")->ok);
    std::string binary = "/* */\nsay 'a";
    binary += '\0';
    binary += "'\n\x01\x02\n";
    EXPECT_FALSE(run(binary)->ok);
    EXPECT_FALSE(
        run("/* */\nsay "
            "((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((("
            "(((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((("
            "((((((((((((((("
            "(((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((("
            "(((((1\n")
            ->ok);
    EXPECT_TRUE(run("/* */\nsay copies('ab', 1000) = copies('ab', 1000)\n")->ok);
    EXPECT_EQ(run("/* */\nsay copies('ab', 100000000)\n")->errorNumber(), 40);
    EXPECT_TRUE(run("/* */\nnumeric digits 1000\nsay 2 ** 3000 > 1\n")->ok);
}

TEST(RexxInterpreter, ContinuationAndLabels) {
    auto o =
        run("/* */\nsay 'a',\n  'b' /* c */,\n  'c'\nsignal x\nsay 'no'\nx: y: say 'labels'\n");
    ASSERT_TRUE(o->ok);
    EXPECT_EQ(o->says, (std::vector<std::string>{"a b c", "labels"}));
}

TEST(RexxInterpreter, ArexxBitFunctions) {
    auto o = run(
        "/* */\nsay c2x(bitset('00'x, 3)) c2x(bitclr('FF'x, 0)) c2x(bitchg('0100'x, 9)) "
        "bittst('80'x, 7) "
        "bittst('80'x, 6)\nsay bitcomp('7F'x, 'FF'x) bitcomp('ab', 'ab') bitcomp('01'x, '0001'x)\n"
        "r = randu(5); say datatype(r, 'N') (r >= 0 & r < 1) (randu(5) = r)\n");
    ASSERT_TRUE(o->ok) << (o->errors.empty() ? "" : o->errors[0]);
    EXPECT_EQ(o->says, (std::vector<std::string>{"08 FE 0300 1 0", "7 -1 -1", "1 1 1"}));
    EXPECT_EQ(run("/* */\nsay bitset('00'x, 8)\n")->errorNumber(), 40);
}

TEST(RexxInterpreter, LeaveAndIterateStayInsideInterpret) {
    // As in Regina: the interpreted code's LEAVE and ITERATE only see its own loops.
    auto o = run("/* */\ndo i = 1 to 5\n  interpret 'if i = 2 then leave'\n  say i\nend\n");
    EXPECT_EQ(o->says, std::vector<std::string>{"1"});
    EXPECT_EQ(o->errorNumber(), 28);
    EXPECT_EQ(o->firstError()->where.line, 3u);
    o = run("/* */\ninterpret 'do i = 1 to 3; if i = 2 then iterate; say i; end'\n");
    ASSERT_TRUE(o->ok);
    EXPECT_EQ(o->says, (std::vector<std::string>{"1", "3"}));
}
