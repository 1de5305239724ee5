#include "parallel/cluster.h"

#include "io/interrupt.h"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

#ifdef SECULAR_HAVE_MPI
#include <mpi.h>
#endif

namespace secular::parallel {

namespace {

// Started by a launcher with more than one rank: OpenMPI's mpirun sets OMPI_COMM_WORLD_SIZE,
// MPICH's and Slurm's PMI_SIZE.
int launched_ranks() {
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
        if (const char* v = std::getenv(name); v != nullptr && *v != '\0') return std::atoi(v);
    }
    return 0;
}

// How long an idle wait sleeps between two looks at the incoming messages: short against a
// grid point (a Floquet cell of the dimer takes about a millisecond), long enough to cost
// nothing.
constexpr std::chrono::microseconds idle_sleep{1000};

}  // namespace

Packer& Packer::put_string(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    return *this;
}

Packer& Packer::put_doubles(const std::vector<double>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    const auto* p = reinterpret_cast<const char*>(v.data());
    bytes_.insert(bytes_.end(), p, p + v.size() * sizeof(double));
    return *this;
}

void Unpacker::take(void* out, std::size_t n) {
    if (bytes_.size() - at_ < n) throw std::runtime_error("a message between MPI ranks is shorter than its contents");
    std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
}

std::string Unpacker::get_string() {
    const auto n = static_cast<std::size_t>(get<std::uint64_t>());
    std::string s(n, '\0');
    take(s.data(), n);
    return s;
}

std::vector<double> Unpacker::get_doubles() {
    const auto n = static_cast<std::size_t>(get<std::uint64_t>());
    if ((bytes_.size() - at_) / sizeof(double) < n) throw std::runtime_error("a message between MPI ranks is shorter than its contents");
    std::vector<double> v(n);
    take(v.data(), n * sizeof(double));
    return v;
}

bool Cluster::built_with_mpi() {
#ifdef SECULAR_HAVE_MPI
    return true;
#else
    return false;
#endif
}

#ifdef SECULAR_HAVE_MPI
struct Cluster::Pending {
    MPI_Request request = MPI_REQUEST_NULL;
    std::vector<char> bytes;
};
#else
struct Cluster::Pending {};
#endif

Cluster::Cluster(int rank, int size, int local_size, void* communicator)
    : rank_(rank), size_(size), local_size_(local_size), communicator_(communicator) {}

Message Cluster::wait_for_root() const {
    for (;;) {
        if (auto m = poll(0)) {
            if (m->tag == final_word) {
                Unpacker u(m->bytes);
                final_status_ = u.get<int>();
                told_ = true;
                throw FollowRoot{};
            }
            return std::move(*m);
        }
        // A Ctrl-C reaches every rank (mpirun passes it on): this one stops too.
        io::check_interrupted();
        std::this_thread::sleep_for(idle_sleep);
    }
}

void Cluster::root_first(const std::function<void()>& step, const std::string& check) const {
    if (root()) {
        std::string failure;
        try {
            step();
        } catch (const std::exception& e) {
            failure = e.what();
            Packer p;
            p.put<char>(0).put_string(failure).put_string(check);
            for (int r = 1; r < size_; ++r) send(r, go, p.bytes());
            throw;
        }
        Packer p;
        p.put<char>(1).put_string("").put_string(check);
        for (int r = 1; r < size_; ++r) send(r, go, p.bytes());
        return;
    }
    const Message m = wait_for_root();
    if (m.tag != go) throw std::runtime_error("rank " + std::to_string(rank_) + ": a message from rank 0 out of turn (tag " + std::to_string(m.tag) + ")");
    Unpacker u(m.bytes);
    const bool ok = u.get<char>() != 0;
    const std::string failure = u.get_string();
    const std::string root_check = u.get_string();
    if (!ok) throw std::runtime_error("rank 0 failed: " + failure);
    if (root_check != check)
        throw std::runtime_error("rank " + std::to_string(rank_) + " read another spec text than rank 0 (the file changed while the ranks started, or " +
                                 "they see different files): every rank must read the same spec");
    step();
}

#ifdef SECULAR_HAVE_MPI

namespace {

MPI_Comm& comm_of(void* p) { return *static_cast<MPI_Comm*>(p); }

}  // namespace

std::unique_ptr<Cluster> Cluster::join(int& argc, char**& argv) {
    if (launched_ranks() <= 1) return nullptr;
    int provided = 0;
    if (MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS)
        throw std::runtime_error("MPI_Init_thread failed");
    if (provided < MPI_THREAD_SERIALIZED) {
        MPI_Finalize();
        throw std::runtime_error("this MPI gives no MPI_THREAD_SERIALIZED (the grid's workers are threads)");
    }
    auto* comm = new MPI_Comm;
    MPI_Comm_dup(MPI_COMM_WORLD, comm);
    int rank = 0, size = 1, local = 1;
    MPI_Comm_rank(*comm, &rank);
    MPI_Comm_size(*comm, &size);
    MPI_Comm shared;
    MPI_Comm_split_type(*comm, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &shared);
    MPI_Comm_size(shared, &local);
    MPI_Comm_free(&shared);
    return std::unique_ptr<Cluster>(new Cluster(rank, size, local, comm));
}

Cluster::~Cluster() {
    try {
        flush();
    } catch (...) {
    }
    // Also after a Ctrl-C: mpirun passes the signal to every rank, each stops at its next point
    // and comes here (mpirun kills one that does not, after its own delay).
    auto* comm = static_cast<MPI_Comm*>(communicator_);
    MPI_Comm_free(comm);
    delete comm;
    MPI_Finalize();
}

void Cluster::send(int destination, Tag tag, std::vector<char> bytes) const {
    auto p = std::make_unique<Pending>();
    p->bytes = std::move(bytes);
    MPI_Isend(p->bytes.data(), static_cast<int>(p->bytes.size()), MPI_BYTE, destination, tag, comm_of(communicator_), &p->request);
    pending_.push_back(std::move(p));
    progress_sends();
}

void Cluster::progress_sends() const {
    std::erase_if(pending_, [](const std::unique_ptr<Pending>& p) {
        int complete = 0;
        MPI_Test(&p->request, &complete, MPI_STATUS_IGNORE);
        return complete != 0;
    });
}

void Cluster::flush() const {
    for (progress_sends(); !pending_.empty(); progress_sends()) {
        // After a Ctrl-C the other rank may be gone: what it has not taken stays (its bytes
        // kept until the Cluster goes, after MPI_Finalize).
        if (io::interrupt_signal() != 0) return;
        std::this_thread::sleep_for(idle_sleep);
    }
}

std::optional<Message> Cluster::poll(int source) const {
    progress_sends();
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(source < 0 ? MPI_ANY_SOURCE : source, MPI_ANY_TAG, comm_of(communicator_), &flag, &status);
    if (flag == 0) return std::nullopt;
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    Message m;
    m.source = status.MPI_SOURCE;
    m.tag = status.MPI_TAG;
    m.bytes.resize(static_cast<std::size_t>(count));
    MPI_Recv(m.bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, comm_of(communicator_), MPI_STATUS_IGNORE);
    return m;
}

#else

std::unique_ptr<Cluster> Cluster::join(int&, char**&) {
    if (launched_ranks() <= 1) return nullptr;
    throw std::runtime_error("started by mpirun with several ranks, but this secular was built without MPI (install libopenmpi-dev and "
                             "configure again): run it without mpirun, or with -n 1");
}

Cluster::~Cluster() = default;

void Cluster::send(int, Tag, std::vector<char>) const { throw std::logic_error("no MPI in this build"); }

void Cluster::progress_sends() const {}

void Cluster::flush() const {}

std::optional<Message> Cluster::poll(int) const { throw std::logic_error("no MPI in this build"); }

#endif

int Cluster::finish(int status, const std::string& message) {
    if (root()) {
        Packer p;
        p.put<int>(status);
        for (int r = 1; r < size_; ++r) send(r, final_word, p.bytes());
        told_ = true;
        flush();
        return status;
    }
    if (!told_ && status != 0) {
        // Stopped on its own (before or in a grid): rank 0 may be waiting for this rank.
        Packer p;
        p.put<int>(status).put_string(message);
        send(0, abort_run, p.bytes());
    }
    flush();
    while (!final_status_) {
        try {
            const Message m = wait_for_root();
            (void)m;  // a grid's messages after this rank stopped: passed over
        } catch (const FollowRoot&) {
        } catch (const io::Interrupted&) {
            return status;  // rank 0 is stopping too; do not wait for it
        }
    }
    return *final_status_;
}

}  // namespace secular::parallel
