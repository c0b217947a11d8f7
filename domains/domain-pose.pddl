; exported by playpen from a run with seed 0
; actions move-s0 move-s1 move-s2 move-s3 move-s4 move-s5 move-s6 move-s7: law robot-position:direction[robot-heading]
; actions push-s0 push-s1 push-s2 push-s3 push-s4 push-s5 push-s6 push-s7: law object-position:direction[robot-heading]
; action turn-down: law robot-heading-angle:down
; action turn-up: law robot-heading-angle:up
; no action: law mean-index:up: it changes the object's bearing, a percept the pose domain reads from the robot's and the object's positions
; no action: law mean-index:down: it changes the object's bearing, a percept the pose domain reads from the robot's and the object's positions
; no action: law min-distance:down: it nears an object the robot sees (the robot runs it while it cannot yet tell where the object stands); the pose domain reads distances from positions
; cells of 0.1 m: the drive law robot-position:direction[robot-heading] moved the robot 0.105 m a step (sd 0.002, over 66 steps of its evaluation), rounded to a centimetre
; 8 sectors of 45 deg, one per neighbouring cell: the turning law robot-heading-angle:up turned the robot 12 deg a step (sd 0.085, over 171 steps of its evaluation), 3.7 steps a sector
; step budgets (learner steps): move 8, push 8, turn-up 8, turn-down 8: twice the steps a cell's diagonal or a sector needs at the measured rate, at least plan.step_budget (8)
; a push lasts at most 236.2 s: 40 manoeuvres of 5.9 s (a turn to a heading drawn at random and a cell's move, 8.43 learner steps of 0.7 s at the measured rates)
; contact at 0.377 m (the push law's context, measured); floor radius 0.6 m
(define (domain playpen-pose-domain)
 (:requirements :strips :typing)
 (:types
    cell offset sector - object
    stance - offset
 )
 (:constants
   s0 s1 s2 s3 s4 s5 s6 s7 - sector
 )
 (:predicates 
             (object-at ?c - cell)
             (robot-at ?o - offset)
             (facing ?s - sector)
             (sector-next ?s1 - sector ?s2 - sector)
             (clear ?o - offset)
             (cell-next-s0 ?c1 - cell ?c2 - cell)
             (offset-next-s0 ?o1 - offset ?o2 - offset)
             (cell-next-s1 ?c1 - cell ?c2 - cell)
             (offset-next-s1 ?o1 - offset ?o2 - offset)
             (cell-next-s2 ?c1 - cell ?c2 - cell)
             (offset-next-s2 ?o1 - offset ?o2 - offset)
             (cell-next-s3 ?c1 - cell ?c2 - cell)
             (offset-next-s3 ?o1 - offset ?o2 - offset)
             (contact-s0 ?o - offset)
             (contact-s1 ?o - offset)
             (contact-s2 ?o - offset)
             (contact-s3 ?o - offset)
             (contact-s4 ?o - offset)
             (contact-s5 ?o - offset)
             (contact-s6 ?o - offset)
             (contact-s7 ?o - offset)
 )
 (:action move-s0
  :parameters ( ?o1 - offset ?o2 - offset)
  :precondition (and (robot-at ?o1) (facing s0) (offset-next-s0 ?o1 ?o2) (clear ?o2))
  :effect (and (not (robot-at ?o1)) (robot-at ?o2)))
 (:action move-s1
  :parameters ( ?o1 - offset ?o2 - offset)
  :precondition (and (robot-at ?o1) (facing s1) (offset-next-s1 ?o1 ?o2) (clear ?o2))
  :effect (and (not (robot-at ?o1)) (robot-at ?o2)))
 (:action move-s2
  :parameters ( ?o1 - offset ?o2 - offset)
  :precondition (and (robot-at ?o1) (facing s2) (offset-next-s2 ?o1 ?o2) (clear ?o2))
  :effect (and (not (robot-at ?o1)) (robot-at ?o2)))
 (:action move-s3
  :parameters ( ?o1 - offset ?o2 - offset)
  :precondition (and (robot-at ?o1) (facing s3) (offset-next-s3 ?o1 ?o2) (clear ?o2))
  :effect (and (not (robot-at ?o1)) (robot-at ?o2)))
 (:action move-s4
  :parameters ( ?o1 - offset ?o2 - offset)
  :precondition (and (robot-at ?o1) (facing s4) (offset-next-s0 ?o2 ?o1) (clear ?o2))
  :effect (and (not (robot-at ?o1)) (robot-at ?o2)))
 (:action move-s5
  :parameters ( ?o1 - offset ?o2 - offset)
  :precondition (and (robot-at ?o1) (facing s5) (offset-next-s1 ?o2 ?o1) (clear ?o2))
  :effect (and (not (robot-at ?o1)) (robot-at ?o2)))
 (:action move-s6
  :parameters ( ?o1 - offset ?o2 - offset)
  :precondition (and (robot-at ?o1) (facing s6) (offset-next-s2 ?o2 ?o1) (clear ?o2))
  :effect (and (not (robot-at ?o1)) (robot-at ?o2)))
 (:action move-s7
  :parameters ( ?o1 - offset ?o2 - offset)
  :precondition (and (robot-at ?o1) (facing s7) (offset-next-s3 ?o2 ?o1) (clear ?o2))
  :effect (and (not (robot-at ?o1)) (robot-at ?o2)))
 (:action turn-up
  :parameters ( ?s1 - sector ?s2 - sector)
  :precondition (and (facing ?s1) (sector-next ?s1 ?s2))
  :effect (and (not (facing ?s1)) (facing ?s2)))
 (:action turn-down
  :parameters ( ?s1 - sector ?s2 - sector)
  :precondition (and (facing ?s1) (sector-next ?s2 ?s1))
  :effect (and (not (facing ?s1)) (facing ?s2)))
 (:action push-s0
  :parameters ( ?behind - stance ?c1 - cell ?c2 - cell)
  :precondition (and (robot-at ?behind) (contact-s0 ?behind) (facing s0) (object-at ?c1) (cell-next-s0 ?c1 ?c2))
  :effect (and (not (object-at ?c1)) (object-at ?c2)))
 (:action push-s1
  :parameters ( ?behind - stance ?c1 - cell ?c2 - cell)
  :precondition (and (robot-at ?behind) (contact-s1 ?behind) (facing s1) (object-at ?c1) (cell-next-s1 ?c1 ?c2))
  :effect (and (not (object-at ?c1)) (object-at ?c2)))
 (:action push-s2
  :parameters ( ?behind - stance ?c1 - cell ?c2 - cell)
  :precondition (and (robot-at ?behind) (contact-s2 ?behind) (facing s2) (object-at ?c1) (cell-next-s2 ?c1 ?c2))
  :effect (and (not (object-at ?c1)) (object-at ?c2)))
 (:action push-s3
  :parameters ( ?behind - stance ?c1 - cell ?c2 - cell)
  :precondition (and (robot-at ?behind) (contact-s3 ?behind) (facing s3) (object-at ?c1) (cell-next-s3 ?c1 ?c2))
  :effect (and (not (object-at ?c1)) (object-at ?c2)))
 (:action push-s4
  :parameters ( ?behind - stance ?c1 - cell ?c2 - cell)
  :precondition (and (robot-at ?behind) (contact-s4 ?behind) (facing s4) (object-at ?c1) (cell-next-s0 ?c2 ?c1))
  :effect (and (not (object-at ?c1)) (object-at ?c2)))
 (:action push-s5
  :parameters ( ?behind - stance ?c1 - cell ?c2 - cell)
  :precondition (and (robot-at ?behind) (contact-s5 ?behind) (facing s5) (object-at ?c1) (cell-next-s1 ?c2 ?c1))
  :effect (and (not (object-at ?c1)) (object-at ?c2)))
 (:action push-s6
  :parameters ( ?behind - stance ?c1 - cell ?c2 - cell)
  :precondition (and (robot-at ?behind) (contact-s6 ?behind) (facing s6) (object-at ?c1) (cell-next-s2 ?c2 ?c1))
  :effect (and (not (object-at ?c1)) (object-at ?c2)))
 (:action push-s7
  :parameters ( ?behind - stance ?c1 - cell ?c2 - cell)
  :precondition (and (robot-at ?behind) (contact-s7 ?behind) (facing s7) (object-at ?c1) (cell-next-s3 ?c2 ?c1))
  :effect (and (not (object-at ?c1)) (object-at ?c2)))
)
