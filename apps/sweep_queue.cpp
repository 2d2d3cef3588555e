// The MPI work queue of `fowtsim sweep` (apps/sweep_queue.hpp).
#include "apps/sweep_queue.hpp"

#include <cstdlib>

#include "core/error.hpp"

#ifdef FOWT_HAVE_MPI
#include <mpi.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <deque>
#include <mutex>
#include <sstream>
#include <thread>
#endif

namespace fowt::apps {

bool mpi_launched() {
  for (const char* k : {"PMIX_NAMESPACE", "PMIX_SERVER_URI41", "PMIX_SERVER_URI4", "PMIX_SERVER_URI3", "PMIX_SERVER_URI2",
                        "OMPI_MCA_orte_hnp_uri", "PMI_FD", "PMI_PORT"})
    if (const char* v = std::getenv(k); v && *v) return true;
  return false;
}

#ifndef FOWT_HAVE_MPI

bool mpi_built() { return false; }
MpiSession::MpiSession() { throw Error("sweep: this fowtsim was built without MPI"); }
MpiSession::~MpiSession() = default;
bool MpiSession::agree(bool ok) const { return ok; }
QueueTotals run_work_queue(const MpiSession&, const std::vector<std::size_t>&, int, const QueueHooks&) {
  throw Error("sweep: this fowtsim was built without MPI");
}

#else

bool mpi_built() { return true; }

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  serialized_ = provided >= MPI_THREAD_SERIALIZED;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

bool MpiSession::agree(bool ok) const {
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD);
  return all != 0;
}

namespace {

constexpr int kTagResult = 11;  ///< worker -> 0: a design's outcome (or, first, design -1: ready)
constexpr int kTagWork = 12;    ///< 0 -> worker: the next design and the files rank 0 has of it (-1: stop)

void put_bytes(std::string& out, const std::string& s) {
  out += std::to_string(s.size());
  out += '\n';
  out += s;
}

std::string get_bytes(const std::string& in, std::size_t& pos) {
  const std::size_t nl = in.find('\n', pos);
  if (nl == std::string::npos) throw Error("sweep: a malformed MPI message");
  const std::size_t n = std::strtoull(in.c_str() + pos, nullptr, 10);
  if (nl + 1 + n > in.size()) throw Error("sweep: a truncated MPI message");
  std::string s = in.substr(nl + 1, n);
  pos = nl + 1 + n;
  return s;
}

std::string pack_files(const DesignFiles& f) {
  std::string s;
  put_bytes(s, std::to_string(f.size()));
  for (const auto& x : f) {
    put_bytes(s, x.first);
    put_bytes(s, x.second);
  }
  return s;
}

DesignFiles unpack_files(const std::string& in, std::size_t& pos) {
  DesignFiles f;
  const std::size_t n = std::strtoull(get_bytes(in, pos).c_str(), nullptr, 10);
  for (std::size_t i = 0; i < n; ++i) {
    std::string name = get_bytes(in, pos);
    f.push_back({name, get_bytes(in, pos)});
  }
  return f;
}

/// design index, then the rest.
std::string with_index(long long i, const std::string& body) {
  std::string s(sizeof(std::int64_t), '\0');
  const std::int64_t v = i;
  std::memcpy(s.data(), &v, sizeof v);
  return s + body;
}

long long index_of(const std::string& m) {
  std::int64_t v = -1;
  if (m.size() >= sizeof v) std::memcpy(&v, m.data(), sizeof v);
  return v;
}

std::string pack_outcome(const DesignOutcome& o) {
  std::ostringstream h;
  h.precision(17);
  h << o.computed << ' ' << o.reused << ' ' << o.failed << ' ' << o.busy_s;
  std::string s;
  put_bytes(s, h.str());
  put_bytes(s, o.error);
  return s + pack_files(o.files);
}

DesignOutcome unpack_outcome(const std::string& in, std::size_t pos) {
  DesignOutcome o;
  std::istringstream h(get_bytes(in, pos));
  h >> o.computed >> o.reused >> o.failed >> o.busy_s;
  o.error = get_bytes(in, pos);
  o.files = unpack_files(in, pos);
  return o;
}

void send(const std::string& m, int to, int tag) {
  MPI_Send(m.data(), static_cast<int>(m.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

/// The next message of `tag` from `from` (MPI_ANY_SOURCE), polled with short sleeps so that a
/// waiting rank leaves its core to the designs (MPI's blocking calls spin); its source in `src`.
std::string receive(int from, int tag, int* src, const std::function<void()>& idle = {}) {
  MPI_Status st;
  for (int flag = 0;;) {
    MPI_Iprobe(from, tag, MPI_COMM_WORLD, &flag, &st);
    if (flag) break;
    if (idle) idle();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  int n = 0;
  MPI_Get_count(&st, MPI_CHAR, &n);
  std::string m(static_cast<std::size_t>(n), '\0');
  MPI_Recv(m.data(), n, MPI_CHAR, st.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  if (src) *src = st.MPI_SOURCE;
  return m;
}

QueueTotals rank0(const MpiSession& mpi, const std::vector<std::size_t>& order, int threads, const QueueHooks& hooks) {
  QueueTotals t;
  t.busy_s.assign(static_cast<std::size_t>(mpi.size()), 0.0);
  t.designs.assign(static_cast<std::size_t>(mpi.size()), 0);
  std::deque<std::size_t> queue(order.begin(), order.end());
  std::mutex mu;  // the queue, the totals, the first error
  auto next = [&](long long& i) {
    std::lock_guard<std::mutex> g(mu);
    if (queue.empty() || !t.error.empty()) return false;
    i = static_cast<long long>(queue.front());
    queue.pop_front();
    return true;
  };
  auto add = [&](int rank, const DesignOutcome& o) {
    std::lock_guard<std::mutex> g(mu);
    t.computed += o.computed;
    t.reused += o.reused;
    t.failed += o.failed;
    t.busy_s[static_cast<std::size_t>(rank)] += o.busy_s;
    ++t.designs[static_cast<std::size_t>(rank)];
    if (!o.error.empty() && t.error.empty()) t.error = o.error;
  };
  std::vector<std::thread> local;
  for (int k = 0; k < threads; ++k)
    local.emplace_back([&] {
      for (long long i; next(i);) {
        DesignOutcome o;
        try {
          o = hooks.run_local(static_cast<std::size_t>(i));
        } catch (const std::exception& e) {
          o.error = e.what();
        }
        add(0, o);
      }
    });
  // The other ranks: each asks (with its last result) and gets the next design, until none is left.
  // A worker with several threads asks once per thread and, when all of them got a -1, says -3.
  int stopped = 0;
  while (stopped < mpi.size() - 1) {
    int src = 0;
    const std::string m = receive(MPI_ANY_SOURCE, kTagResult, &src);
    const long long done = index_of(m);
    if (done >= 0) {
      DesignOutcome o = unpack_outcome(m, sizeof(std::int64_t));
      try {
        if (o.error.empty()) hooks.store(static_cast<std::size_t>(done), o);
      } catch (const std::exception& e) {
        o.error = e.what();
      }
      add(src, o);
    } else if (done == -3) {  // a worker whose threads have all been told to stop
      ++stopped;
      continue;
    }
    long long i = -1;
    std::string body;
    if (next(i)) {
      try {
        body = pack_files(hooks.cached(static_cast<std::size_t>(i)));
      } catch (const std::exception&) {
        body = pack_files({});
      }
    }
    send(with_index(i, body), src, kTagWork);
  }
  for (auto& th : local) th.join();
  return t;
}

QueueTotals worker(const MpiSession& mpi, int threads, const QueueHooks& hooks) {
  QueueTotals t;
  std::mutex comm, mu;
  if (!mpi.serialized()) threads = 1;
  auto body = [&] {
    std::string last = with_index(-1, "");
    for (;;) {
      std::string w;
      {
        std::lock_guard<std::mutex> g(comm);
        send(last, 0, kTagResult);
        w = receive(0, kTagWork, nullptr);
      }
      const long long i = index_of(w);
      if (i < 0) return;
      std::size_t pos = sizeof(std::int64_t);
      DesignOutcome o;
      try {
        o = hooks.run_remote(static_cast<std::size_t>(i), unpack_files(w, pos));
      } catch (const std::exception& e) {
        o.error = e.what();
      }
      {
        std::lock_guard<std::mutex> g(mu);
        t.computed += o.computed;
        t.reused += o.reused;
        t.failed += o.failed;
      }
      last = with_index(i, pack_outcome(o));
    }
  };
  std::vector<std::thread> th;
  for (int k = 0; k < threads; ++k) th.emplace_back(body);
  for (auto& x : th) x.join();
  send(with_index(-3, ""), 0, kTagResult);
  return t;
}

}  // namespace

QueueTotals run_work_queue(const MpiSession& mpi, const std::vector<std::size_t>& order, int threads, const QueueHooks& hooks) {
  return mpi.rank() == 0 ? rank0(mpi, order, threads, hooks) : worker(mpi, threads, hooks);
}

#endif

}  // namespace fowt::apps
