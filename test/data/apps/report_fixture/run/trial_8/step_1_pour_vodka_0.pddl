(define (problem step_1) (:domain micro))
