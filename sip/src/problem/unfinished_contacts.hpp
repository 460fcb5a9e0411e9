// The gate of extra contacts while the planner does not take them (private to sip; docs/method.md,
// section 7). A Problem with a `contacts` entry is refused at construction, with an error saying
// so, unless a detail::UnfinishedContacts is alive on the calling thread: the sip tests use it to
// test the parts that are in (the decision vector, the files, the dynamics with the wrenches,
// the rows) before the whole is. It goes once `sipline plan` plans and certifies contacts.
#pragma once

namespace sipline::sip::detail {

class UnfinishedContacts {
 public:
  UnfinishedContacts() { ++depth(); }
  ~UnfinishedContacts() { --depth(); }
  UnfinishedContacts(const UnfinishedContacts&) = delete;
  UnfinishedContacts& operator=(const UnfinishedContacts&) = delete;
  static bool allowed() { return depth() > 0; }

 private:
  static int& depth() {
    thread_local int d = 0;
    return d;
  }
};

}  // namespace sipline::sip::detail
