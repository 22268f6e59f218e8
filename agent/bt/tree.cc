#include "agent/bt/tree.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace irl::agent::bt {

Tree::Tree(std::unique_ptr<Node> root)
    : root_(std::move(root)), observers_(std::make_unique<internal::ObserverList>()) {
  if (root_ == nullptr) throw std::invalid_argument("behaviour tree: null root");
  root_->observers_ = observers_.get();
}

Tree::~Tree() {
  if (root_) root_->observers_ = nullptr;
}

Tree::Tree(Tree&&) noexcept = default;
Tree& Tree::operator=(Tree&& other) noexcept {
  if (this != &other) {
    if (root_) root_->observers_ = nullptr;
    root_ = std::move(other.root_);
    observers_ = std::move(other.observers_);
    tick_count_ = other.tick_count_;
    last_time_s_ = other.last_time_s_;
  }
  return *this;
}

void Tree::CheckTime(double now_s, const char* what) const {
  if (!std::isfinite(now_s)) {
    throw std::invalid_argument(std::string("behaviour tree: ") + what + " at a non-finite time");
  }
  if (last_time_s_ && now_s < *last_time_s_) {
    throw std::invalid_argument(std::string("behaviour tree: ") + what + " at " +
                                std::to_string(now_s) + " s, before the previous tick at " +
                                std::to_string(*last_time_s_) + " s");
  }
}

Status Tree::Tick(double now_s) {
  CheckTime(now_s, "tick");
  observers_->tick = tick_count_;
  last_time_s_ = now_s;
  ++tick_count_;
  return root_->Tick(now_s);
}

void Tree::Halt(double now_s) {
  CheckTime(now_s, "halt");
  last_time_s_ = now_s;
  root_->Halt(now_s);
}

void Tree::Halt() { Halt(last_time_s_.value_or(0.0)); }

std::unique_ptr<Node> Tree::ReplaceRoot(std::unique_ptr<Node> root) {
  if (root == nullptr) throw std::invalid_argument("behaviour tree: null root");
  Halt();
  root_->observers_ = nullptr;
  std::unique_ptr<Node> old = std::move(root_);
  root_ = std::move(root);
  root_->observers_ = observers_.get();
  return old;
}

void Tree::AddObserver(StatusObserver* observer) {
  if (observer == nullptr) throw std::invalid_argument("behaviour tree: null observer");
  auto& list = observers_->observers;
  if (std::find(list.begin(), list.end(), observer) != list.end()) {
    throw std::invalid_argument("behaviour tree: observer added twice");
  }
  list.push_back(observer);
}

void Tree::RemoveObserver(StatusObserver* observer) {
  auto& list = observers_->observers;
  list.erase(std::remove(list.begin(), list.end(), observer), list.end());
}

}  // namespace irl::agent::bt
