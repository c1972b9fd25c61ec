// The spare search process: started after a call, taken by the next. See
// search_ahead.hpp.
#include "planning/search_ahead.hpp"

#include <unistd.h>

#include <utility>

#include "foon/error.hpp"

namespace foon::detail {
namespace {

std::vector<std::string> current_environment() {
  std::vector<std::string> out;
  for (char** e = environ; e != nullptr && *e != nullptr; ++e) out.emplace_back(*e);
  return out;
}

}  // namespace

std::unique_ptr<SpareSearch> SearchAhead::take(const std::vector<std::string>& argv) {
  std::unique_ptr<SpareSearch> spare;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    spare = std::move(spare_);
  }
  if (spare == nullptr) return nullptr;
  if (spare->argv != argv || spare->environment != current_environment() ||
      !spare->process->waiting()) {
    return nullptr;  // stopped and reaped here, its folder removed
  }
  return spare;
}

void SearchAhead::start(SubprocessRequest request) {
  auto spare = std::make_unique<SpareSearch>();
  try {
    spare->directory = std::make_unique<TemporaryDirectory>("foon-fd-");
  } catch (const IoError&) {
    return;  // the next call makes its own folder and reports what fails
  }
  request.working_directory = spare->directory->path();
  spare->argv = request.argv;
  spare->environment = current_environment();
  spare->process = std::make_unique<PendingSubprocess>(std::move(request));
  if (!spare->process->started()) return;
  std::unique_ptr<SpareSearch> old;
  const std::lock_guard<std::mutex> lock(mutex_);
  old = std::move(spare_);
  spare_ = std::move(spare);
}

void SearchAhead::stop() {
  std::unique_ptr<SpareSearch> old;
  const std::lock_guard<std::mutex> lock(mutex_);
  old = std::move(spare_);
}

}  // namespace foon::detail
