#include "coons/kernel/large_stack.h"

#include <pthread.h>

#include <cstring>
#include <exception>
#include <string>

namespace coons::kernel {
namespace {

struct Job {
  const std::function<void()>* work;
  std::exception_ptr error;
};

void* RunJob(void* arg) {
  Job* job = static_cast<Job*>(arg);
  try {
    (*job->work)();
  } catch (...) {
    job->error = std::current_exception();
  }
  return nullptr;
}

}  // namespace

Status RunWithLargeStack(const std::function<void()>& work, std::size_t stackBytes) {
  pthread_attr_t attr;
  if (int rc = pthread_attr_init(&attr); rc != 0)
    return MakeError(ErrorCode::kInternal,
                     std::string("cannot set up a thread: ") + std::strerror(rc));
  Job job{&work, nullptr};
  pthread_t thread;
  int rc = pthread_attr_setstacksize(&attr, stackBytes);
  if (rc == 0) rc = pthread_create(&thread, &attr, RunJob, &job);
  pthread_attr_destroy(&attr);
  if (rc != 0) {
    return MakeError(ErrorCode::kInternal, "cannot start a thread with a " +
                                               std::to_string(stackBytes >> 20) +
                                               " MiB stack: " + std::strerror(rc));
  }
  pthread_join(thread, nullptr);
  if (job.error) std::rethrow_exception(job.error);
  return {};
}

}  // namespace coons::kernel
