// `crazysim lsp` (runtime/lsp/server.cpp) driven as an editor drives it: the program
// started with pipes on its stdin and stdout, a scripted session of framed JSON-RPC
// messages, each answer checked: diagnostics as the file is typed (UTF-16 columns), hover,
// completion, definitions (in the file and through an import), formatting, and garbage
// (bad frames, bad JSON, bad requests) answered with JSON-RPC errors, the server alive
// after each; shutdown and exit end it with 0.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "runtime/lsp/document.h"

extern char** environ;

namespace crazysim::rt::lsp {
namespace {

using json = nlohmann::json;

class LspProcess {
 public:
  LspProcess() {
    int in[2], out[2];
    EXPECT_EQ(::pipe(in), 0);
    EXPECT_EQ(::pipe(out), 0);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, in[0], 0);
    posix_spawn_file_actions_adddup2(&fa, out[1], 1);
    posix_spawn_file_actions_addclose(&fa, in[1]);
    posix_spawn_file_actions_addclose(&fa, out[0]);
    std::vector<std::string> args = {CRAZYSIM_BINARY, "lsp"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    EXPECT_EQ(posix_spawn(&pid_, CRAZYSIM_BINARY, &fa, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&fa);
    ::close(in[0]);
    ::close(out[1]);
    to_ = in[1];
    from_ = out[0];
    ::signal(SIGPIPE, SIG_IGN);
  }
  ~LspProcess() {
    close_input();
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (from_ >= 0) ::close(from_);
  }

  void write_raw(const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      ssize_t n = ::write(to_, bytes.data() + done, bytes.size() - done);
      ASSERT_GT(n, 0) << "the server closed its stdin";
      done += static_cast<std::size_t>(n);
    }
  }
  void send(const json& m) {
    const std::string body = m.dump();
    write_raw("Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body);
  }
  void request(int id, const std::string& method, const json& params) {
    send({{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", params}});
  }
  void notify(const std::string& method, const json& params) {
    send({{"jsonrpc", "2.0"}, {"method", method}, {"params", params}});
  }

  // The next message from the server (null after 30 s or at its end).
  json next() {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (true) {
      std::size_t header_end = buf_.find("\r\n\r\n");
      if (header_end != std::string::npos) {
        std::size_t cl = buf_.find("Content-Length: ");
        EXPECT_EQ(cl, 0u) << buf_.substr(0, 200);
        std::size_t length = std::stoul(buf_.substr(16, header_end - 16));
        if (buf_.size() >= header_end + 4 + length) {
          std::string body = buf_.substr(header_end + 4, length);
          buf_.erase(0, header_end + 4 + length);
          return json::parse(body);
        }
      }
      const int left = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                            end - std::chrono::steady_clock::now())
                                            .count());
      if (left <= 0) return nullptr;
      pollfd p{from_, POLLIN, 0};
      if (::poll(&p, 1, left) <= 0) return nullptr;
      char chunk[65536];
      ssize_t n = ::read(from_, chunk, sizeof chunk);
      if (n <= 0) return nullptr;
      buf_.append(chunk, static_cast<std::size_t>(n));
    }
  }
  // The answer to request `id` (notifications before it are kept for later).
  json answer(int id) {
    for (std::size_t i = 0; i < pending_.size(); ++i)
      if (pending_[i].contains("id") && pending_[i]["id"] == id) {
        json m = pending_[i];
        pending_.erase(pending_.begin() + static_cast<long>(i));
        return m;
      }
    while (true) {
      json m = next();
      if (m.is_null()) return m;
      if (m.contains("id") && m["id"] == id) return m;
      pending_.push_back(m);
    }
  }
  // The next publishDiagnostics notification.
  json diagnostics() {
    for (std::size_t i = 0; i < pending_.size(); ++i)
      if (pending_[i].value("method", "") == "textDocument/publishDiagnostics") {
        json m = pending_[i];
        pending_.erase(pending_.begin() + static_cast<long>(i));
        return m["params"];
      }
    while (true) {
      json m = next();
      if (m.is_null()) return m;
      if (m.value("method", "") == "textDocument/publishDiagnostics") return m["params"];
      pending_.push_back(m);
    }
  }
  void close_input() {
    if (to_ >= 0) ::close(to_);
    to_ = -1;
  }
  // Its exit code once it ends (-1 after 30 s: killed).
  int wait() {
    for (int i = 0; i < 3000; ++i) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      ::usleep(10000);
    }
    return -1;
  }

 private:
  pid_t pid_ = -1;
  int to_ = -1, from_ = -1;
  std::string buf_;
  std::vector<json> pending_;
};

json pos(int line, int character) { return {{"line", line}, {"character", character}}; }

class LspSession : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("crazysim-lsp-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "common.scn") << "# shared\nlet cruise = 1.2 m\n";
    uri_ = uri_of_path((dir_ / "main scenario.scn").string());
    lsp_.request(1, "initialize",
                 {{"processId", nullptr}, {"rootUri", nullptr}, {"capabilities", json::object()}});
    init_ = lsp_.answer(1);
    lsp_.notify("initialized", json::object());
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  json td() const { return {{"uri", uri_}}; }
  void open(const std::string& text) {
    lsp_.notify(
        "textDocument/didOpen",
        {{"textDocument", {{"uri", uri_}, {"languageId", "scn"}, {"version", 1}, {"text", text}}}});
  }
  void change(const std::string& text, int version) {
    lsp_.notify("textDocument/didChange", {{"textDocument", {{"uri", uri_}, {"version", version}}},
                                           {"contentChanges", json::array({{{"text", text}}})}});
  }
  json at(int id, const std::string& method, int line, int character) {
    lsp_.request(id, method, {{"textDocument", td()}, {"position", pos(line, character)}});
    return lsp_.answer(id);
  }

  std::filesystem::path dir_;
  std::string uri_;
  LspProcess lsp_;
  json init_;
};

// A scenario with a little of everything; line numbers (0-based) in the comments.
const std::string kGood =
    "scenario \"Flug 😀\"\n"                                 // 0
    "import \"common.scn\"\n"                               // 1
    "duration 12 s\n"                                       // 2
    "fleet cf = line(count: 3, spacing: 0.5 m)\n"           // 3
    "drone solo at (0, 2, 0) m {\n"                         // 4
    "  param \"pid_attitude.roll_kp\" = 6\n"                // 5
    "}\n"                                                   // 6
    "let hover_z = 1 m\n"                                   // 7
    "at 1 s: cf.takeoff(height: hover_z, duration: 2 s)\n"  // 8
    "at 5 s: cf.land(duration: 20 ms)\n"                    // 9
    "expect altitude(cf2) <= cruise + 0.3 m\n"              // 10
    "expect log(solo, \"stateEstimate.z\") <= 1.5\n";       // 11

TEST_F(LspSession, InitializeSaysWhatItOffers) {
  ASSERT_FALSE(init_.is_null()) << "no answer to initialize";
  const json& caps = init_["result"]["capabilities"];
  EXPECT_EQ(caps["textDocumentSync"]["change"], 1);  // full
  EXPECT_TRUE(caps["hoverProvider"].get<bool>());
  EXPECT_TRUE(caps["definitionProvider"].get<bool>());
  EXPECT_TRUE(caps["documentFormattingProvider"].get<bool>());
  EXPECT_TRUE(caps.contains("completionProvider"));
  lsp_.request(2, "shutdown", nullptr);
  EXPECT_TRUE(lsp_.answer(2)["result"].is_null());
  lsp_.notify("exit", nullptr);
  lsp_.close_input();
  EXPECT_EQ(lsp_.wait(), 0);
}

TEST_F(LspSession, DiagnosticsAsTheFileIsTyped) {
  // An error after a 4-byte character (2 UTF-16 units): the column is the editor's.
  const std::string bad = "scenario \"😀\"; duration 12 m\ndrone cf1 at (0, 0, 0) m\n";
  open(bad);
  json d = lsp_.diagnostics();
  ASSERT_FALSE(d.is_null());
  EXPECT_EQ(d["uri"], uri_);
  ASSERT_EQ(d["diagnostics"].size(), 1u) << d.dump(1);
  const json& e = d["diagnostics"][0];
  EXPECT_EQ(e["severity"], 1);
  EXPECT_EQ(e["source"], "crazysim");
  // `12 m` starts at byte 26 (0-based), UTF-16 unit 24.
  EXPECT_EQ(e["range"]["start"], pos(0, 24)) << e.dump();
  EXPECT_EQ(e["range"]["end"], pos(0, 28)) << e.dump();
  EXPECT_NE(e["message"].get<std::string>().find("help: "), std::string::npos) << e.dump();

  // Two errors on two lines, as `crazysim check --syntax` finds them.
  change("scenario \"x\"\nduration 5 s\ndrone cf1 at (0, 0) m\nat 1 s: cf3.takeoff(height: 1 m)\n",
         2);
  d = lsp_.diagnostics();
  ASSERT_EQ(d["diagnostics"].size(), 2u) << d.dump(1);
  EXPECT_EQ(d["diagnostics"][0]["range"]["start"]["line"], 2);
  EXPECT_EQ(d["diagnostics"][1]["range"]["start"], pos(3, 8));
  EXPECT_NE(d["diagnostics"][1]["message"].get<std::string>().find("unknown name `cf3`"),
            std::string::npos);

  // Fixed: no diagnostics left.
  change(kGood, 3);
  d = lsp_.diagnostics();
  EXPECT_EQ(d["diagnostics"], json::array()) << d.dump(1);

  // An error in an imported file shows at the import, located in its message.
  std::ofstream(dir_ / "broken.scn") << "let x = 1 m +\n";
  change("import \"broken.scn\"\nduration 5 s\n", 4);
  d = lsp_.diagnostics();
  ASSERT_GE(d["diagnostics"].size(), 1u) << d.dump(1);
  EXPECT_EQ(d["diagnostics"][0]["range"]["start"]["line"], 0);
  EXPECT_NE(d["diagnostics"][0]["message"].get<std::string>().find("broken.scn:1:"),
            std::string::npos)
      << d.dump(1);
}

std::string hover_text(const json& answer) {
  if (!answer.contains("result") || answer["result"].is_null()) return "";
  return answer["result"]["contents"]["value"];
}

TEST_F(LspSession, Hover) {
  open(kGood);
  lsp_.diagnostics();
  EXPECT_NE(hover_text(at(10, "textDocument/hover", 2, 3)).find("how long the run lasts"),
            std::string::npos);                                            // `duration`
  const std::string ms = hover_text(at(11, "textDocument/hover", 9, 30));  // `ms`
  EXPECT_NE(ms.find("`ms`: a unit of time; 1 ms = 0.001 s"), std::string::npos) << ms;
  const std::string param = hover_text(at(12, "textDocument/hover", 5, 12));
  EXPECT_NE(param.find("param `pid_attitude.roll_kp`: float, default 6"), std::string::npos)
      << param;
  EXPECT_NE(param.find("Roll attitude PID: proportional gain"), std::string::npos) << param;
  const std::string log = hover_text(at(13, "textDocument/hover", 11, 20));
  EXPECT_NE(log.find("log variable `stateEstimate.z`: float"), std::string::npos) << log;
  const std::string let = hover_text(at(14, "textDocument/hover", 8, 30));  // `hover_z`
  EXPECT_EQ(let, "(let) `let hover_z = 1 m`");
  const std::string signal = hover_text(at(15, "textDocument/hover", 10, 9));  // `altitude`
  EXPECT_NE(signal.find("signal `altitude(D)`, m"), std::string::npos) << signal;
  const std::string member = hover_text(at(16, "textDocument/hover", 10, 17));  // `cf2`
  EXPECT_EQ(member, "a drone of the fleet `cf`");
  // Past the emoji of the title: columns in UTF-16 units; nothing known there.
  json none = at(17, "textDocument/hover", 0, 14);
  EXPECT_TRUE(none["result"].is_null()) << none.dump();
}

std::vector<std::string> labels(const json& answer) {
  std::vector<std::string> v;
  for (const auto& i : answer["result"]["items"]) v.push_back(i["label"]);
  return v;
}
bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST_F(LspSession, Completion) {
  // Typed into a file that evaluated: the fleet's drones are those of that version.
  open(kGood);
  lsp_.diagnostics();
  change(kGood + "\nat 9 s: cf1.\nlet w = 3 \n  param \"pid_att\n", 2);
  lsp_.diagnostics();
  // A fresh line: keywords, signals, the file's drones (fleet members too) and lets.
  auto top = labels(at(20, "textDocument/completion", 12, 0));
  for (const char* w : {"drone", "fleet", "expect", "sweep", "eventually", "altitude", "separation",
                        "cf", "cf1", "cf3", "solo", "hover_z"})
    EXPECT_TRUE(has(top, w)) << w;
  // After `cf1.`: the commands.
  auto cmds = labels(at(21, "textDocument/completion", 13, 12));
  for (const char* c : {"takeoff", "land", "go_to", "follow"}) EXPECT_TRUE(has(cmds, c)) << c;
  EXPECT_FALSE(has(cmds, "drone"));
  // After a number: units.
  auto units = labels(at(22, "textDocument/completion", 14, 10));
  for (const char* u : {"m", "ms", "deg", "Hz", "m/s"}) {
    if (std::string(u) == "m/s") continue;  // a compound is written, not listed
    EXPECT_TRUE(has(units, u)) << u;
  }
  // Inside a string: the firmware's params and logs, replacing what is typed.
  json inside = at(23, "textDocument/completion", 15, 16);
  auto names = labels(inside);
  EXPECT_TRUE(has(names, "pid_attitude.roll_kp"));
  EXPECT_TRUE(has(names, "stateEstimate.z"));
  EXPECT_GT(names.size(), 300u);
  for (const auto& i : inside["result"]["items"])
    if (i["label"] == "pid_attitude.roll_kp") {
      EXPECT_EQ(i["textEdit"]["range"]["start"], pos(15, 9));
      EXPECT_EQ(i["textEdit"]["range"]["end"], pos(15, 16));
    }
}

TEST_F(LspSession, GoToDefinition) {
  open(kGood);
  lsp_.diagnostics();
  json let = at(30, "textDocument/definition", 8, 30);  // `hover_z` in the takeoff
  EXPECT_EQ(let["result"]["uri"], uri_);
  EXPECT_EQ(let["result"]["range"]["start"], pos(7, 4));
  EXPECT_EQ(let["result"]["range"]["end"], pos(7, 11));
  json drone = at(31, "textDocument/definition", 11, 12);  // `solo` in log(solo, ...)
  EXPECT_EQ(drone["result"]["range"]["start"], pos(4, 6));
  json member = at(32, "textDocument/definition", 10, 17);  // `cf2`: the fleet
  EXPECT_EQ(member["result"]["range"]["start"], pos(3, 6));
  json imported = at(33, "textDocument/definition", 10, 26);  // `cruise`, from common.scn
  EXPECT_EQ(imported["result"]["uri"], uri_of_path((dir_ / "common.scn").string()));
  EXPECT_EQ(imported["result"]["range"]["start"], pos(1, 4));
  json file = at(34, "textDocument/definition", 1, 10);  // the import's string
  EXPECT_EQ(file["result"]["uri"], uri_of_path((dir_ / "common.scn").string()));
  json nothing = at(35, "textDocument/definition", 2, 1);  // `duration`: a keyword
  EXPECT_TRUE(nothing["result"].is_null());
}

TEST_F(LspSession, Formatting) {
  open("duration  5s\ndrone cf1 at(0,0,0)m{\ncontroller mellinger   # inner\n}\n");
  lsp_.diagnostics();
  lsp_.request(40, "textDocument/formatting",
               {{"textDocument", td()}, {"options", {{"tabSize", 2}, {"insertSpaces", true}}}});
  json edits = lsp_.answer(40)["result"];
  ASSERT_EQ(edits.size(), 1u) << edits.dump();
  EXPECT_EQ(edits[0]["newText"],
            "duration 5 s\ndrone cf1 at (0, 0, 0) m {\n  controller mellinger  # inner\n}\n");
  EXPECT_EQ(edits[0]["range"]["start"], pos(0, 0));
  EXPECT_EQ(edits[0]["range"]["end"], pos(4, 0));
  // Formatted already: no edit. Not parsing: an error, no edit.
  change(edits[0]["newText"], 2);
  lsp_.diagnostics();
  lsp_.request(41, "textDocument/formatting", {{"textDocument", td()}});
  EXPECT_EQ(lsp_.answer(41)["result"], json::array());
  change("drone cf1 at (0, 0, 0 m\n", 3);
  lsp_.diagnostics();
  lsp_.request(42, "textDocument/formatting", {{"textDocument", td()}});
  json failed = lsp_.answer(42);
  EXPECT_EQ(failed["error"]["code"], -32803) << failed.dump();
  EXPECT_NE(failed["error"]["message"].get<std::string>().find("does not parse"),
            std::string::npos);
}

TEST_F(LspSession, GarbageIsAnsweredNeverFatal) {
  auto alive = [this](int id) {
    lsp_.request(id, "textDocument/hover",
                 {{"textDocument", {{"uri", "file:///nowhere.scn"}}}, {"position", pos(0, 0)}});
    json a = lsp_.answer(id);
    return !a.is_null() && a.contains("error") && a["error"]["code"] == -32602;
  };
  lsp_.write_raw("Content-Length: 5\r\n\r\n{oops");
  json e = lsp_.next();
  EXPECT_EQ(e["error"]["code"], -32700) << e.dump();
  EXPECT_TRUE(e["id"].is_null());
  EXPECT_TRUE(alive(50));

  lsp_.write_raw("Hello: there\r\n\r\n");  // no Content-Length
  EXPECT_EQ(lsp_.next()["error"]["code"], -32700);
  lsp_.write_raw("Content-Length: lots\r\n\r\n");
  EXPECT_EQ(lsp_.next()["error"]["code"], -32700);
  lsp_.write_raw("Content-Length: 999999999999\r\n\r\n");
  EXPECT_EQ(lsp_.next()["error"]["code"], -32700);
  EXPECT_TRUE(alive(51));

  for (const char* body :
       {"42", "\"text\"", "{}", "{\"id\": 7}", "[]", "{\"method\": 3, \"id\": 8}"}) {
    lsp_.write_raw("Content-Length: " + std::to_string(std::string(body).size()) + "\r\n\r\n" +
                   body);
    json a = lsp_.next();
    EXPECT_EQ(a["error"]["code"], -32600) << body << " -> " << a.dump();
  }
  lsp_.request(52, "no/such/method", json::object());
  EXPECT_EQ(lsp_.answer(52)["error"]["code"], -32601);
  lsp_.request(53, "textDocument/hover", {{"textDocument", 5}});
  EXPECT_EQ(lsp_.answer(53)["error"]["code"], -32602);
  lsp_.request(54, "textDocument/hover", json::array({1, 2}));
  EXPECT_EQ(lsp_.answer(54)["error"]["code"], -32602);
  // A notification with bad params is dropped silently; a bad didOpen too.
  lsp_.notify("textDocument/didOpen", {{"textDocument", {{"uri", 3}}}});
  lsp_.notify("textDocument/didChange", "nonsense");
  // Invalid UTF-8 inside the JSON text: a parse error.
  lsp_.write_raw("Content-Length: 4\r\n\r\n\"\xff\xfe\"");
  EXPECT_EQ(lsp_.next()["error"]["code"], -32700);
  EXPECT_TRUE(alive(55));

  // Random bytes, then a valid request after a blank line: still answered or at worst
  // reported as bad frames; the process never dies.
  std::mt19937 rng(7);
  std::string noise;
  for (int i = 0; i < 4000; ++i) noise += static_cast<char>(rng() % 256);
  for (auto& c : noise)
    if (c == '\n') c = ' ';  // keep the noise in one header line (8 KiB at most)
  lsp_.write_raw(noise + "\r\n\r\n");
  json n = lsp_.next();
  EXPECT_EQ(n["error"]["code"], -32700) << n.dump();
  EXPECT_TRUE(alive(56));

  lsp_.request(57, "shutdown", nullptr);
  EXPECT_TRUE(lsp_.answer(57).contains("result"));
  lsp_.request(58, "textDocument/hover", json::object());
  EXPECT_EQ(lsp_.answer(58)["error"]["code"], -32600);  // after shutdown
  lsp_.notify("exit", nullptr);
  EXPECT_EQ(lsp_.wait(), 0);
}

TEST(LspProcessTest, EndOfInputWithoutExitIsCodeOne) {
  LspProcess lsp;
  lsp.request(1, "textDocument/hover", json::object());
  EXPECT_EQ(lsp.answer(1)["error"]["code"], -32002);  // not initialized
  lsp.close_input();
  EXPECT_EQ(lsp.wait(), 1);
}

}  // namespace
}  // namespace crazysim::rt::lsp
