#include "cli_fixture.hpp"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>

namespace ssao::testing {

namespace fs = std::filesystem;

::testing::AssertionResult IsOneLine(const std::string& text) {
  if (!text.empty() && text.find('\n') == text.size() - 1) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "expected exactly one line, got \"" << text << "\"";
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

GBuffer readAo(const fs::path& path) {
  Imf::InputFile file(path.c_str());
  const Imf::ChannelList& channels = file.header().channels();
  const Imf::Channel* y = channels.findChannel("Y");
  EXPECT_NE(y, nullptr) << path << " has no channel Y";
  if (y != nullptr) {
    EXPECT_EQ(y->type, Imf::FLOAT) << path << ": channel Y is not FLOAT";
  }
  int count = 0;
  for (auto it = channels.begin(); it != channels.end(); ++it) ++count;
  EXPECT_EQ(count, 1) << path << " has other channels than Y";
  ChannelRequest request;
  request.depth = "Y";
  return readGBuffer(path.string(), request);
}

std::vector<float> readInputDepth(const fs::path& path) {
  return readGBuffer(path.string(), ChannelRequest{}).depth;
}

nlohmann::json readJson(const fs::path& path) {
  return nlohmann::json::parse(readBytes(path));
}

void CliTest::SetUp() {
  temp_ = std::make_unique<TempDir>("ssao-cli");
  root_ = temp_->path();
  fs::create_directories(root_ / "work");
}

void CliTest::TearDown() {
  temp_.reset();
}

void CliTest::addInput(const std::string& name) const {
  copyIn(kBlenderExr, name);
  copyIn(kBlenderJson, fs::path(name).replace_extension(".json").string());
}

fs::path CliTest::copyIn(const fs::path& from, const std::string& name) const {
  fs::copy_file(from, path(name), fs::copy_options::overwrite_existing);
  return path(name);
}

RunResult CliTest::ssao(const std::vector<std::string>& args,
                        const std::vector<std::string>& extra_env) const {
  return runSsao(args, root_, extra_env);
}

std::string CliTest::capturedStdout() const {
  return readBytes(root_ / "stdout");
}

std::set<std::string> CliTest::listing() const {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir())) {
    names.insert(entry.path().filename().string());
  }
  return names;
}

void CliTest::expectError(const RunResult& r, int code, const std::string& mention,
                          const std::vector<std::string>& outputs) const {
  EXPECT_TRUE(r.exited) << r;
  EXPECT_EQ(r.exit_code, code) << r;
  EXPECT_TRUE(IsOneLine(r.err));
  EXPECT_TRUE(Contains(r.err, mention)) << "stderr does not mention '" << mention << "': " << r;
  for (const std::string& name : outputs) EXPECT_FALSE(fs::exists(path(name))) << name;
}

void CliTest::expectSuccess(const RunResult& r) const {
  EXPECT_TRUE(r.exited) << r;
  EXPECT_EQ(r.exit_code, 0) << r;
}

}  // namespace ssao::testing
