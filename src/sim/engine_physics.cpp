// Object motion and collisions (rcssserver src/object.cpp MPObject::_inc with goal-post handling,
// src/stadium.cpp Stadium::collisions / calcCollisionPos / calcBallCollisionPos).
#include <array>
#include <cmath>

#include "fs/sim/engine.h"
#include "fs/sim/referee.h"

namespace fs::sim {

namespace {

/// Centre of the goal post nearest to `pos` (rcssserver object.cpp nearestPost).
Vector2D nearest_post(const Vector2D& pos, double goal_width) {
  const double x = geom::kPitchLength * 0.5 - geom::kGoalPostRadius;
  const double y = goal_width * 0.5 + geom::kGoalPostRadius;
  return {pos.x > 0 ? x : -x, pos.y > 0 ? y : -y};
}

/// First intersection of segment a->b with the circle (c, r), entering from outside.
bool segment_circle(const Vector2D& a, const Vector2D& b, const Vector2D& c, double r, Vector2D& hit) {
  const Vector2D d = b - a;
  const Vector2D f = a - c;
  const double A = d.dot(d);
  if (A <= 0.0) return false;
  const double B = 2.0 * f.dot(d);
  const double C = f.dot(f) - r * r;
  if (C < 0.0) return false;  // starts inside: handled by the push-out
  const double disc = B * B - 4.0 * A * C;
  if (disc <= 0.0) return false;
  const double t = (-B - std::sqrt(disc)) / (2.0 * A);
  if (t < 0.0 || t > 1.0) return false;
  hit = a + d * t;
  return true;
}

/// `v` mirrored at the line through the origin perpendicular to `normal` (elastic reflection).
Vector2D reflect(const Vector2D& v, const Vector2D& normal) {
  const double l2 = normal.length_sq();
  if (l2 <= 0.0) return v;
  return v - normal * (2.0 * v.dot(normal) / l2);
}
}  // namespace

void Engine::move_object(int idx) {
  const bool is_ball = idx == kBallIndex;
  PlayerState* p = is_ball ? nullptr : &players_[idx];
  Vector2D& pos = is_ball ? ball_.pos : p->pos;
  Vector2D& vel = is_ball ? ball_.vel : p->vel;
  Vector2D& accel = is_ball ? ball_.accel : p->accel;
  const PlayerType* t = is_ball ? nullptr : &type_of(*p);
  const double max_a = is_ball ? sp_.ball_accel_max : sp_.player_accel_max;
  const double max_s = is_ball ? sp_.ball_speed_max : t->player_speed_max;
  const double decay = is_ball ? sp_.ball_decay : t->player_decay;
  const double size = is_ball ? sp_.ball_size : t->player_size;
  const double randp =
      is_ball ? sp_.ball_rand : sp_.player_rand * (p->side == Side::Left ? sp_.prand_factor_l : sp_.prand_factor_r);

  if (accel.x != 0.0 || accel.y != 0.0) {
    const double a = accel.length();
    if (a > max_a) accel *= max_a / a;
    vel += accel;
    const double s = vel.length();
    if (s > max_s) vel *= max_s / s;
  }
  // Noise is drawn even for a resting object, as rcssserver does (keeps the RNG stream identical).
  vel += noise_vector(randp * vel.length());

  // Goal posts: push out of an overlapped post, then reflect the path off posts it crosses.
  const double post_r = geom::kGoalPostRadius + size;
  bool post_hit = false;
  Vector2D post = nearest_post(pos, sp_.goal_width);
  if ((pos - post).length() < post_r) {
    Vector2D diff = pos - post;
    if (diff.length() < kEps) diff = Vector2D::polar(post_r, drand(-180.0, 180.0));
    pos = post + diff.with_length(post_r * 1.0001);
    if (vel.x != 0.0 || vel.y != 0.0) vel = reflect(vel, post - pos);
    post_hit = true;
  }
  Vector2D new_pos = pos + vel;
  for (int loop = 0; loop < 4; ++loop) {
    Vector2D hit;
    const Vector2D p1 = nearest_post(pos, sp_.goal_width), p2 = nearest_post(new_pos, sp_.goal_width);
    Vector2D c;
    if (segment_circle(pos, new_pos, p1, post_r, hit)) c = p1;
    else if (!(p1 == p2) && segment_circle(pos, new_pos, p2, post_r, hit)) c = p2;
    else break;
    const Vector2D rem = reflect(new_pos - hit, c - hit);
    pos = hit;
    new_pos = hit + rem;
    vel = rem.with_length(vel.length());
    post_hit = true;
  }
  pos = new_pos;
  vel *= decay;
  accel = {};
  if (p && post_hit) {
    p->collided_post = true;
    p->state |= state_bit::kPostCollide;
  }
}

void Engine::collisions() {
  // Positions are accumulated per object and averaged (MPObject::collide / moveToCollisionPos).
  std::array<Vector2D, kBallIndex + 1> acc{};
  std::array<int, kBallIndex + 1> cnt{};
  std::array<bool, kBallIndex + 1> collided{};
  auto obj_pos = [&](int i) -> Vector2D& { return i == kBallIndex ? ball_.pos : players_[i].pos; };
  auto obj_size = [&](int i) { return i == kBallIndex ? sp_.ball_size : type_of(players_[i]).player_size; };
  auto collide_pos = [&](int i, const Vector2D& at) {
    acc[i] += at;
    ++cnt[i];
    collided[i] = true;
  };
  auto separate = [&](int a, int b) {  // calcCollisionPos
    const Vector2D pa = obj_pos(a), pb = obj_pos(b);
    const Vector2D mid = (pa + pb) * 0.5;
    const double half = (obj_size(a) + obj_size(b)) * 0.5 + kEps;
    Vector2D ma = pa - mid, mb = pb - mid;
    if (pa == pb || (ma.length() < kEps && mb.length() < kEps)) {
      const double ang = drand(-180.0, 180.0);
      ma = Vector2D::polar(half, ang);
      mb = Vector2D::polar(half, ang + 180.0);
    } else {
      ma = ma.with_length(half);
      mb = mb.with_length(half);
    }
    const double min_d2 = std::pow(obj_size(a) + obj_size(b), 2);
    for (int k = 0; k < 10 && ((mid + ma) - (mid + mb)).length_sq() < min_d2; ++k) {
      ma *= 1.0001;
      mb *= 1.0001;
    }
    collide_pos(a, mid + ma);
    collide_pos(b, mid + mb);
  };

  for (int loop = 0; loop < 10; ++loop) {
    bool col = false;
    acc.fill({});
    cnt.fill(0);
    for (int i = 0; i < kBallIndex; ++i) {
      PlayerState& p = players_[i];
      if (!p.enabled || i == catcher_) continue;
      const double r = sp_.ball_size + type_of(p).player_size;
      if ((ball_.pos - p.pos).length_sq() >= r * r) continue;
      col = true;
      p.collided_ball = true;
      p.state |= state_bit::kBallCollide;
      referee_->ball_touched(p);
      if (pm_ == PlayMode::PlayOn) {
        separate(kBallIndex, i);
      } else {  // calcBallCollisionPos: the ball stays, the player is moved
        Vector2D b2p = p.pos - ball_.pos;
        b2p = (b2p.x == 0.0 && b2p.y == 0.0) ? Vector2D::polar(r + kEps, drand(-180.0, 180.0))
                                             : b2p.with_length(r + kEps);
        collide_pos(kBallIndex, ball_.pos);
        collide_pos(i, ball_.pos + b2p);
      }
    }
    for (int i = 0; i < kBallIndex - 1; ++i) {
      if (!players_[i].enabled) continue;
      for (int j = i + 1; j < kBallIndex; ++j) {
        if (!players_[j].enabled) continue;
        const double r = type_of(players_[i]).player_size + type_of(players_[j]).player_size;
        if ((players_[i].pos - players_[j].pos).length_sq() >= r * r) continue;
        col = true;
        for (int k : {i, j}) {
          players_[k].collided_player = true;
          players_[k].state |= state_bit::kPlayerCollide;
        }
        separate(i, j);
      }
    }
    for (int i = 0; i <= kBallIndex; ++i)
      if (cnt[i] > 0) obj_pos(i) = acc[i] / cnt[i];
    if (!col) break;
  }
  for (int i = 0; i <= kBallIndex; ++i) {
    if (!collided[i]) continue;
    if (i == kBallIndex) ball_.vel *= -0.1;
    else players_[i].vel *= -0.1;
  }
}

}  // namespace fs::sim
