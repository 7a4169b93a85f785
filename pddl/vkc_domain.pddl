; The VKC planning domain (Jiao et al., "Efficient task planning for mobile manipulation: a
; virtual kinematic chain perspective", IROS 2021; Sec. II-A of the paper): only pick and place.
;
; pick  ?o      extends the VKC with a virtual attachment to ?o: a movable object, or the
;               handle of an articulated one;
; place ?o ?t   moves what the VKC carries to ?t and breaks the attachment: a movable object
;               onto a support or into an open container; an articulated object to one of its
;               joint poses, open_pose or closed_pose.
; The gripper holds one thing at a time; an object inside a container that is not open cannot
; be picked, nor can anything be put into it. A grasp passes only the openings it comes in
; through (services/core/grasp_kinds.py): what is picked from a container open at the top is
; held from above and cannot go in through a side, what is picked from one open at a side is
; held from the side and cannot go down into a top; placing it on a support lets it be picked
; again (a regrasp). The state validator measures the held-from facts from the grasp itself.
; A pick the executive could not carry out (no motion reaches the object: another stands in
; front of it) is deferred: it waits until something has been placed, which may have cleared
; the way.
(define (domain vkc)
  (:requirements :strips :typing :equality :negative-preconditions
                 :disjunctive-preconditions :universal-preconditions :conditional-effects)
  (:types entity pose - object)
  (:constants open_pose closed_pose - pose)
  (:predicates
    (movable ?o - object)
    (articulated ?o - object)
    (support ?s - object)
    (container ?c - object)
    (on ?o - object ?s - object)
    (inside ?o - object ?c - object)
    (open ?a - object)
    (closed ?a - object)
    (holding ?o - object)
    (handempty)
    (opens-up ?c - object)
    (opens-aside ?c - object)
    (held-from-above ?o - object)
    (held-from-side ?o - object)
    (deferred ?o - object))

  (:action pick
    :parameters (?o - entity)
    :precondition (and (handempty) (not (deferred ?o))
                       (or (movable ?o) (articulated ?o))
                       (forall (?c - entity) (or (not (inside ?o ?c)) (open ?c))))
    :effect (and (holding ?o) (not (handempty))
                 (forall (?s - entity) (and (not (on ?o ?s)) (not (inside ?o ?s))))
                 (forall (?c - entity)
                   (and (when (and (inside ?o ?c) (opens-up ?c)) (held-from-above ?o))
                        (when (and (inside ?o ?c) (opens-aside ?c)) (held-from-side ?o))))))

  (:action place
    :parameters (?o - entity ?t - object)
    :precondition (and (holding ?o) (not (= ?o ?t))
                       (or (and (movable ?o) (support ?t))
                           (and (movable ?o) (container ?t) (open ?t)
                                (or (not (opens-aside ?t)) (not (held-from-above ?o)))
                                (or (not (opens-up ?t)) (not (held-from-side ?o))))
                           (and (articulated ?o) (or (= ?t open_pose) (= ?t closed_pose)))))
    :effect (and (not (holding ?o)) (handempty) (not (held-from-above ?o)) (not (held-from-side ?o))
                 (forall (?x - entity) (not (deferred ?x)))
                 (when (and (movable ?o) (support ?t)) (on ?o ?t))
                 (when (and (movable ?o) (container ?t)) (inside ?o ?t))
                 (when (and (articulated ?o) (= ?t open_pose)) (and (open ?o) (not (closed ?o))))
                 (when (and (articulated ?o) (= ?t closed_pose))
                       (and (closed ?o) (not (open ?o)))))))
