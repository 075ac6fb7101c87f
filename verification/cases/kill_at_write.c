// Crash-point injection for the output tests (LD_PRELOAD shim, test code only).
//
// Counts the calls that change files under the directory KILL_DIR: write, pwrite, pwrite64,
// pwritev, rename, unlink. With KILL_AT=N (N >= 1) the process sends itself SIGKILL just before the
// Nth such call, which is where a kill from outside could land between two system calls (a
// process that dies never tears one). With KILL_AT=0 nothing is killed and the number of calls
// is written to the file KILL_COUNT at exit: the number of crash points a run has.
// With FULL_AT=N instead, the disk fills up at the Nth call: from it on every write under
// KILL_DIR fails with ENOSPC (a rename or unlink still succeeds, as on a full file system).
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>

static long calls = 0;

static const char* watched_dir(void) {
  const char* d = getenv("KILL_DIR");
  return d && *d ? d : NULL;
}

static int under_dir(const char* path) {
  const char* d = watched_dir();
  if (!d || !path) return 0;
  char full[PATH_MAX];
  if (path[0] != '/') {
    if (!getcwd(full, sizeof full)) return 0;
    strncat(full, "/", sizeof full - strlen(full) - 1);
    strncat(full, path, sizeof full - strlen(full) - 1);
    path = full;
  }
  return strncmp(path, d, strlen(d)) == 0;
}

static int fd_under_dir(int fd) {
  if (!watched_dir() || fd < 0) return 0;
  char link[64], target[PATH_MAX];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, target, sizeof target - 1);
  if (n <= 0) return 0;
  target[n] = '\0';
  return under_dir(target);
}

static void crash_point(void) {
  ++calls;
  const char* at = getenv("KILL_AT");
  if (at && atol(at) == calls) kill(getpid(), SIGKILL);
}

// A write call under KILL_DIR: counted; 1 when the disk is full (FULL_AT reached).
static int disk_full(void) {
  crash_point();
  const char* full = getenv("FULL_AT");
  if (full && atol(full) > 0 && calls >= atol(full)) {
    errno = ENOSPC;
    return 1;
  }
  return 0;
}

__attribute__((destructor)) static void report(void) {
  const char* at = getenv("KILL_AT");
  const char* out = getenv("KILL_COUNT");
  if (at && atol(at) == 0 && out) {
    FILE* f = fopen(out, "w");
    if (f) {
      fprintf(f, "%ld\n", calls);
      fclose(f);
    }
  }
}

#define NEXT(name) ((__typeof__(&name))dlsym(RTLD_NEXT, #name))

ssize_t write(int fd, const void* buf, size_t n) {
  if (fd_under_dir(fd) && disk_full()) return -1;
  return NEXT(write)(fd, buf, n);
}
ssize_t pwrite(int fd, const void* buf, size_t n, off_t off) {
  if (fd_under_dir(fd) && disk_full()) return -1;
  return NEXT(pwrite)(fd, buf, n, off);
}
ssize_t pwrite64(int fd, const void* buf, size_t n, off64_t off) {
  if (fd_under_dir(fd) && disk_full()) return -1;
  return NEXT(pwrite64)(fd, buf, n, off);
}
ssize_t pwritev(int fd, const struct iovec* iov, int cnt, off_t off) {
  if (fd_under_dir(fd) && disk_full()) return -1;
  return NEXT(pwritev)(fd, iov, cnt, off);
}
int rename(const char* from, const char* to) {
  if (under_dir(to)) crash_point();
  return NEXT(rename)(from, to);
}
int unlink(const char* path) {
  if (under_dir(path)) crash_point();
  return NEXT(unlink)(path);
}
