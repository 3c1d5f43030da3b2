// libgloss system calls (EXCPT 0 in the virtual environment) and the file
// sandbox, driven from assembled snippets.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "asm_harness.h"
#include "orgsim/isa/syscalls.h"

namespace orgsim::isa {
namespace {

using test::AsmMachine;

constexpr uint32_t kStrings = 0xFF800000;  // L1 data: guest strings
constexpr uint32_t kBlocks = 0xFF801000;   // argument blocks, 32 bytes each
constexpr uint32_t kResults = 0xFF802000;  // R0, R1, R2 after each call
constexpr uint32_t kBuffer = 0xFF803000;

struct Call {
  uint32_t nr;
  std::vector<uint32_t> args;
};

class Syscalls : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/orgsim-sandbox-XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { std::system(("rm -rf " + dir_).c_str()); }

  // Places a NUL-terminated guest string and returns its address.
  uint32_t str(const std::string& s) {
    const uint32_t at = kStrings + next_str_;
    m_.mem.write_block(at, s.c_str(), uint32_t(s.size() + 1));
    next_str_ += uint32_t(s.size() + 4) & ~3u;
    return at;
  }

  // Runs the calls in order; result(k) gives call k's R0/R1/R2.
  StopReason run(const std::vector<Call>& calls, const std::string& sandbox,
                 std::vector<std::string> argv = {"prog"}) {
    HostSyscalls host(std::move(argv), sandbox);
    host.attach(m_.cpu);
    std::string src = "P1.L = 0x2000; P1.H = 0xff80;\n";
    for (size_t k = 0; k < calls.size(); ++k) {
      const uint32_t block = kBlocks + uint32_t(32 * k);
      m_.mem.write_block(block, calls[k].args.data(), uint32_t(4 * calls[k].args.size()));
      char line[160];
      std::snprintf(line, sizeof line,
                    "P0 = %u; R0.L = 0x%x; R0.H = 0x%x; EXCPT 0; [P1++] = R0; [P1++] = R1; "
                    "[P1++] = R2;\n",
                    calls[k].nr, block & 0xFFFF, block >> 16);
      src += line;
    }
    return m_.run(src);
  }

  uint32_t result(size_t call, unsigned reg) {
    uint32_t v = 0;
    m_.mem.read_block(kResults + uint32_t(12 * call + 4 * reg), &v, 4);
    return v;
  }

  AsmMachine m_;
  std::string dir_;
  uint32_t next_str_ = 0;
};

TEST_F(Syscalls, FileRoundTripInsideTheSandbox) {
  const uint32_t name = str("sub/data.txt");
  ASSERT_EQ(mkdir((dir_ + "/sub").c_str(), 0755), 0);
  m_.mem.write_block(kBuffer, "hello", 5);
  constexpr uint32_t kCreatRdwr = 0x0200 | 0x0400 | 2;  // newlib O_CREAT | O_TRUNC | O_RDWR
  ASSERT_EQ(run({{GLOSS_open, {name, kCreatRdwr}},
                 {GLOSS_write, {3, kBuffer, 5}},
                 {GLOSS_lseek, {3, 1, 0}},
                 {GLOSS_read, {3, kBuffer + 0x100, 16}},
                 {GLOSS_fstat, {3, kBuffer + 0x200}},
                 {GLOSS_close, {3}},
                 {GLOSS_stat, {name, kBuffer + 0x300}},
                 {GLOSS_close, {3}}},
                dir_),
            StopReason::Exited);
  EXPECT_EQ(result(0, 0), 3u);  // the first free descriptor
  EXPECT_EQ(result(1, 0), 5u);
  EXPECT_EQ(result(2, 0), 1u);
  EXPECT_EQ(result(3, 0), 4u);
  char back[5] = {};
  m_.mem.read_block(kBuffer + 0x100, back, 4);
  EXPECT_STREQ(back, "ello");
  EXPECT_EQ(result(4, 0), 0u);
  uint32_t size = 0, mode = 0;
  m_.mem.read_block(kBuffer + 0x200 + 16, &size, 4);  // st_size in libgloss's layout
  m_.mem.read_block(kBuffer + 0x200 + 4, &mode, 4);
  EXPECT_EQ(size, 5u);
  EXPECT_TRUE(S_ISREG(mode));
  EXPECT_EQ(result(5, 0), 0u);
  EXPECT_EQ(result(6, 0), 0u);
  m_.mem.read_block(kBuffer + 0x300 + 16, &size, 4);
  EXPECT_EQ(size, 5u);
  EXPECT_EQ(result(7, 0), 0xFFFFFFFFu);  // closed already
  EXPECT_EQ(result(7, 2), 9u);           // EBADF
  std::ifstream f(dir_ + "/sub/data.txt");
  std::string text;
  f >> text;
  EXPECT_EQ(text, "hello");
}

TEST_F(Syscalls, AbsolutePathsAreRootedInTheSandbox) {
  std::ofstream(dir_ + "/abs.txt") << "x";
  const uint32_t name = str("/abs.txt");
  ASSERT_EQ(run({{GLOSS_open, {name, 0}}, {GLOSS_unlink, {name}}}, dir_), StopReason::Exited);
  EXPECT_EQ(result(0, 0), 3u);
  EXPECT_EQ(result(1, 0), 0u);
  EXPECT_NE(access((dir_ + "/abs.txt").c_str(), F_OK), 0);
}

TEST_F(Syscalls, EscapesAreRefused) {
  const std::string outside = dir_ + "-outside";
  std::ofstream(outside) << "secret";
  ASSERT_EQ(symlink(outside.c_str(), (dir_ + "/link").c_str()), 0);
  ASSERT_EQ(symlink("/etc", (dir_ + "/etc").c_str()), 0);
  const uint32_t up = str("../" + outside.substr(outside.rfind('/') + 1));
  const uint32_t link = str("link");
  const uint32_t etc = str("etc/passwd");
  const uint32_t deep = str("a/../../x");
  ASSERT_EQ(run({{GLOSS_open, {up, 0}},
                 {GLOSS_open, {link, 0}},
                 {GLOSS_open, {etc, 0}},
                 {GLOSS_stat, {link, kBuffer}},
                 {GLOSS_unlink, {up}},
                 {GLOSS_open, {deep, 0}}},
                dir_),
            StopReason::Exited);
  for (size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(result(k, 0), 0xFFFFFFFFu) << k;
    EXPECT_NE(result(k, 2), 0u) << k;
  }
  EXPECT_EQ(result(0, 2), 13u);                 // EACCES
  EXPECT_EQ(access(outside.c_str(), F_OK), 0);  // unlink refused
  std::remove(outside.c_str());
}

TEST_F(Syscalls, NoSandboxMeansNoFiles) {
  const uint32_t name = str("anything");
  ASSERT_EQ(run({{GLOSS_open, {name, 0}}, {GLOSS_stat, {name, kBuffer}}}, ""), StopReason::Exited);
  EXPECT_EQ(result(0, 0), 0xFFFFFFFFu);
  EXPECT_EQ(result(0, 2), 13u);
  EXPECT_EQ(result(1, 2), 13u);
}

TEST_F(Syscalls, StandardStreamsPassThrough) {
  int pipefd[2];
  ASSERT_EQ(pipe(pipefd), 0);
  const int saved = dup(0);
  dup2(pipefd[0], 0);
  ASSERT_EQ(write(pipefd[1], "in!", 3), 3);
  close(pipefd[1]);
  const StopReason r = run({{GLOSS_read, {0, kBuffer, 10}}}, "");
  dup2(saved, 0);
  close(saved);
  close(pipefd[0]);
  ASSERT_EQ(r, StopReason::Exited);
  EXPECT_EQ(result(0, 0), 3u);
  char back[4] = {};
  m_.mem.read_block(kBuffer, back, 3);
  EXPECT_STREQ(back, "in!");
}

TEST_F(Syscalls, ArgumentsAndIdentity) {
  ASSERT_EQ(run({{GLOSS_argc, {}},
                 {GLOSS_argnlen, {1}},
                 {GLOSS_argn, {1, kBuffer}},
                 {GLOSS_argnlen, {3}},
                 {GLOSS_getpid, {}},
                 {GLOSS_time, {}},
                 {GLOSS_kill, {7, 9}},
                 {GLOSS_chdir, {0}}},
                "", {"prog", "alpha", "b"}),
            StopReason::Exited);
  EXPECT_EQ(result(0, 0), 3u);
  EXPECT_EQ(result(1, 0), 5u);
  EXPECT_EQ(result(2, 0), kBuffer);
  char arg[6] = {};
  m_.mem.read_block(kBuffer, arg, 6);
  EXPECT_STREQ(arg, "alpha");
  EXPECT_EQ(result(3, 0), 0xFFFFFFFFu);
  EXPECT_EQ(result(3, 2), 22u);  // EINVAL
  EXPECT_EQ(result(4, 0), kGuestPid);
  EXPECT_GT(result(5, 0), 1600000000u);
  EXPECT_EQ(result(6, 2), 1u);   // EPERM: only itself
  EXPECT_EQ(result(7, 2), 88u);  // ENOSYS in newlib's numbering
}

TEST_F(Syscalls, ExitAndKillSelfStopTheRun) {
  ASSERT_EQ(run({{GLOSS_exit, {300}}}, ""), StopReason::Exited);
  EXPECT_EQ(m_.cpu.exit_code(), 300 & 0xFF);
  AsmMachine k;
  HostSyscalls host({"prog"}, "");
  host.attach(k.cpu);
  const uint32_t args[2] = {kGuestPid, 6};
  k.mem.write_block(kBlocks, args, 8);
  ASSERT_EQ(k.run("P0 = 9; R0.L = 0x1000; R0.H = 0xff80; EXCPT 0;"), StopReason::Killed);
  EXPECT_EQ(k.cpu.exit_code(), 6);
}

TEST(SyscallErrno, NewlibNumbering) {
  EXPECT_EQ(to_newlib_errno(ENOENT), 2u);
  EXPECT_EQ(to_newlib_errno(EACCES), 13u);
  EXPECT_EQ(to_newlib_errno(ENOSYS), 88u);
  EXPECT_EQ(to_newlib_errno(ENAMETOOLONG), 91u);
  EXPECT_EQ(to_newlib_errno(ELOOP), 92u);
}

}  // namespace
}  // namespace orgsim::isa
