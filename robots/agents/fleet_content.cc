#include "robots/agents/fleet_content.h"

#include <charconv>
#include <cmath>
#include <set>

#include "platform/protocols/request_responder.h"

namespace coral::robots::agents {

using acl::SlExpression;

namespace {

SlExpression number(double v) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
  return SlExpression::word(std::string(buffer, end));
}

SlExpression word(const char* w) { return SlExpression::word(w); }

SlExpression goal_term(const FleetGoal& g) {
  return SlExpression::list({word("goal"), word(":id"), SlExpression::word(std::to_string(g.id)),
                             word(":x"), number(g.x), word(":y"), number(g.y)});
}

SlExpression sequence(std::vector<SlExpression> items) {
  items.insert(items.begin(), word("sequence"));
  return SlExpression::list(std::move(items));
}

SlExpression reach_one(const FleetGoal& g) {
  return SlExpression::list({word("reach"), word(":goal"), goal_term(g)});
}

std::string content_of(SlExpression e) { return SlExpression::list({std::move(e)}).to_string(); }

// The one expression of a content `(( … ))`.
SlExpression only_expression(const acl::AclMessage& m, const char* what) {
  std::vector<SlExpression> content;
  try {
    content = acl::parse_sl_sequence(m.content);
  } catch (const acl::ParseError& e) {
    throw platform::NotUnderstood(std::string(what) + ": the content is not SL: " + e.what());
  }
  if (content.size() != 1 || !content[0].is_list() || content[0].items.size() != 1)
    throw platform::NotUnderstood(std::string(what) +
                                  ": the content is not ((…)): " + m.content.substr(0, 80));
  return content[0].items[0];
}

double number_of(const SlExpression* e, const std::string& where) {
  if (!e || !e->is_atom()) throw platform::NotUnderstood(where + " is missing");
  double v = 0;
  const char* begin = e->text.data();
  const char* end = begin + e->text.size();
  auto [ptr, ec] = std::from_chars(begin, end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v))
    throw platform::NotUnderstood(where + " is not a finite number: \"" + e->text + "\"");
  return v;
}

int id_of(const SlExpression* e, const std::string& where) {
  const double v = number_of(e, where);
  if (v != std::floor(v) || v < 0 || v > 1e6)
    throw platform::NotUnderstood(where + " is not a goal id (a whole number 0…10⁶)");
  return static_cast<int>(v);
}

FleetGoal goal_of(const SlExpression& term, const std::string& where) {
  if (term.head() != "goal") throw platform::NotUnderstood(where + " is not (goal :id :x :y)");
  return {id_of(term.slot("id"), where + " :id"), number_of(term.slot("x"), where + " :x"),
          number_of(term.slot("y"), where + " :y")};
}

// The items of `(sequence …)`.
std::vector<SlExpression> items_of(const SlExpression* e, const std::string& where) {
  if (!e || e->head() != "sequence") throw platform::NotUnderstood(where + " is not a sequence");
  return {e->items.begin() + 1, e->items.end()};
}

SlExpression reach_of(const acl::AclMessage& m, const char* what) {
  SlExpression expression = only_expression(m, what);
  if (expression.head() != "reach")
    throw platform::NotUnderstood(std::string(what) + ": expected (reach …), got " +
                                  expression.to_string().substr(0, 60));
  return expression;
}

}  // namespace

std::string cfp_content(const std::vector<FleetGoal>& goals) {
  std::vector<SlExpression> terms;
  for (const auto& g : goals) terms.push_back(goal_term(g));
  return content_of(SlExpression::list({word("reach"), word(":goals"), sequence(terms)}));
}

std::string costs_content(const std::vector<GoalCost>& costs) {
  std::vector<SlExpression> terms;
  for (const auto& c : costs)
    terms.push_back(
        SlExpression::list({word("cost"), word(":goal"), SlExpression::word(std::to_string(c.goal)),
                            word(":value"), number(c.value)}));
  return content_of(SlExpression::list({word("costs"), sequence(terms)}));
}

std::string accept_content(const FleetGoal& goal) { return content_of(reach_one(goal)); }

std::string goal_done_content(const FleetGoal& goal) {
  return content_of(SlExpression::list({word("done"), reach_one(goal)}));
}

std::string goal_failure_content(const FleetGoal& goal, const std::string& proposition,
                                 const std::string& detail) {
  return SlExpression::list({reach_one(goal), SlExpression::list({SlExpression::word(proposition),
                                                                  SlExpression::string(detail)})})
      .to_string();
}

std::string refuse_content(const std::string& proposition, const std::string& detail) {
  return content_of(
      SlExpression::list({SlExpression::word(proposition), SlExpression::string(detail)}));
}

std::vector<FleetGoal> parse_cfp(const acl::AclMessage& cfp) {
  const SlExpression reach = reach_of(cfp, "cfp");
  std::vector<FleetGoal> goals;
  std::set<int> ids;
  for (const auto& term : items_of(reach.slot("goals"), "cfp: :goals")) {
    goals.push_back(goal_of(term, "cfp: goal " + std::to_string(goals.size())));
    if (!ids.insert(goals.back().id).second)
      throw platform::NotUnderstood("cfp: goal id " + std::to_string(goals.back().id) +
                                    " appears twice");
  }
  if (goals.empty()) throw platform::NotUnderstood("cfp: no goal");
  return goals;
}

std::vector<GoalCost> parse_costs(const acl::AclMessage& propose) {
  const SlExpression e = only_expression(propose, "propose");
  if (e.head() != "costs" || e.items.size() != 2)
    throw platform::NotUnderstood("propose: expected (costs (sequence …))");
  std::vector<GoalCost> costs;
  for (const auto& term : items_of(&e.items[1], "propose: costs")) {
    const std::string where = "propose: cost " + std::to_string(costs.size());
    if (term.head() != "cost") throw platform::NotUnderstood(where + " is not (cost :goal :value)");
    costs.push_back({id_of(term.slot("goal"), where + " :goal"),
                     number_of(term.slot("value"), where + " :value")});
  }
  return costs;
}

FleetGoal parse_accept(const acl::AclMessage& accept) {
  const SlExpression reach = reach_of(accept, "accept-proposal");
  const SlExpression* goal = reach.slot("goal");
  if (!goal) throw platform::NotUnderstood("accept-proposal: (reach) without :goal");
  return goal_of(*goal, "accept-proposal: :goal");
}

FleetGoal parse_goal_result(const acl::AclMessage& result) {
  std::vector<SlExpression> content;
  try {
    content = acl::parse_sl_sequence(result.content);
  } catch (const acl::ParseError& e) {
    throw platform::NotUnderstood(std::string("result: the content is not SL: ") + e.what());
  }
  // inform ((done (reach :goal …))) or failure ((reach :goal …) (proposition "…")).
  const SlExpression* reach = nullptr;
  if (content.size() == 1 && content[0].is_list() && !content[0].items.empty()) {
    const SlExpression& first = content[0].items[0];
    if (first.head() == "done" && first.items.size() == 2) reach = &first.items[1];
    if (first.head() == "reach") reach = &first;
  }
  if (!reach || reach->head() != "reach" || !reach->slot("goal"))
    throw platform::NotUnderstood(
        "result: expected ((done (reach :goal …))) or "
        "((reach :goal …) (…)), got " +
        result.content.substr(0, 80));
  return goal_of(*reach->slot("goal"), "result: :goal");
}

}  // namespace coral::robots::agents
